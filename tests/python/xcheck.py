"""Helpers of the cross-check tests: locating FMUs, running the Rust master, reading its CSV, writing small SSP
systems into a test's tmp_path, and comparing results bit for bit."""

from __future__ import annotations

import csv
import math
import pathlib
import shutil
import struct
import subprocess
import zipfile
from xml.sax.saxutils import quoteattr

from conftest import FMU_DIR, MASTER, SSP_DIR, TEST_FMU3_DIR, TEST_FMU_DIR


def need(path, what):
    """The path, or a clear failure (not a skip) naming what is missing and how to get it."""
    path = pathlib.Path(path)
    if not path.exists():
        raise AssertionError(f"{what} is missing: {path} does not exist (run `cargo xtask fmus`)")
    return path


def fmu(model_id):
    """A shipped FMU (target/fmu/<id>.fmu)."""
    return need(FMU_DIR / f"{model_id}.fmu", f"the {model_id} FMU")


def test_fmu(model_id="Passthrough"):
    """A test-only FMU (target/fmu-test/<id>.fmu)."""
    return need(TEST_FMU_DIR / f"{model_id}.fmu", f"the test FMU {model_id}")


def test_fmu3(model_id):
    """An FMI 3.0 C test FMU (target/fmu3-test/<id>.fmu, from tests/test_fmu3_c)."""
    return need(TEST_FMU3_DIR / f"{model_id}.fmu", f"the FMI 3.0 test FMU {model_id}")


def flat_columns(result):
    """fmpy's result as {column: [float, ...]} with its array columns split element by element under the
    master's names (`y[2]`, `C[1,3]`: 1-based, row-major)."""
    import numpy as np
    out = {}
    for name in result.dtype.names:
        col = result[name]
        if col.ndim == 1:
            out[name] = [float(x) for x in col]
            continue
        for idx in np.ndindex(*col.shape[1:]):
            key = f"{name}[{','.join(str(i + 1) for i in idx)}]"
            out[key] = [float(row[idx]) for row in col]
    return out


# SSP 1.0 connector types of the FMI 3.0 variable types (SSP 1.0 knows only FMI 2.0's).
_SSP_TYPE = {"Float32": "Real", "Float64": "Real", "Binary": "String", **{
    t: "Integer" for t in ("Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64")}}


def ssp(name):
    """A packaged system of the paper (target/ssp/<name>.ssp)."""
    return need(SSP_DIR / f"{name}.ssp", f"the system {name}")


def master_exe():
    return need(MASTER, "the Rust master binary")


def run_master(args, check=True, timeout=1200, env=None):
    """Runs `master ARGS...`; on failure (with check) raises with the command, exit code and stderr."""
    cmd = [str(master_exe()), *map(str, args)]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
    if check and p.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} exited with {p.returncode}\nstdout:\n{p.stdout[-3000:]}\n"
                             f"stderr:\n{p.stderr[-3000:]}")
    return p


def read_csv(path):
    """{column: [float, ...]} from a CSV with a header row (quoted or not) and numeric rows."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    assert rows, f"{path} is empty"
    header = rows[0]
    out = {h: [] for h in header}
    assert len(out) == len(header), f"{path}: duplicate columns in {header}"
    for i, r in enumerate(rows[1:], 2):
        assert len(r) == len(header), f"{path}:{i}: {len(r)} fields, header has {len(header)}"
        for h, x in zip(header, r):
            out[h].append(_number(x))
    return out


def _number(text):
    t = text.strip()
    if t in ("true", "True"):
        return 1.0
    if t in ("false", "False"):
        return 0.0
    return float(t)


def one_error_line(p):
    """The one `error:` line of a run that failed with exit status 1 (the master's promise for bad input)."""
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    assert p.returncode == 1, (p.returncode, p.stderr)
    assert len(lines) == 1 and lines[0].startswith("error: "), p.stderr
    return lines[0]


def master_me(tmp_path, fmu, *extra, events=False):
    """The master's Model Exchange run of `fmu` into `tmp_path/<stem>.csv`, read back; the rows just
    before and after each event too if `events` (fmpy's record_events)."""
    return master_simulate(fmu, tmp_path / f"{pathlib.Path(fmu).stem}.csv", "--interface-type", "ModelExchange",
                           "-q", "--record-events", str(events).lower(), *extra)


def fmpy_me(fmu, events=False, **kw):
    """fmpy's Model Exchange run of `fmu`, the referee of `master_me`."""
    from fmpy import simulate_fmu
    return simulate_fmu(str(fmu), fmi_type="ModelExchange", record_events=events, **kw)


def master_simulate(target, out_csv, *extra, **kw):
    """`master simulate TARGET --output OUT ...` and the CSV it wrote."""
    run_master(["simulate", target, "--output", out_csv, *extra], **kw)
    return read_csv(out_csv)


def bits(x):
    """The IEEE-754 bit pattern of a float (so that -0.0 != 0.0 and NaN == NaN of the same payload)."""
    return struct.unpack("<q", struct.pack("<d", float(x)))[0]


def assert_bit_identical(a, b, columns, label_a="a", label_b="b", offset_b=0, times_rel_tol=1e-12):
    """Every column equal bit for bit at every common row; b's row i + offset_b pairs with a's row i.
    Times must agree within a relative tolerance (tools count time differently: t+h, t0+n*h, nanoseconds).
    On failure the message names the first differing column, row, time and both values."""
    n = min(len(a["time"]), len(b["time"]) - offset_b)
    assert n > 1, f"too few common rows: {label_a} {len(a['time'])}, {label_b} {len(b['time'])}"
    for i in range(n):
        ta, tb = a["time"][i], b["time"][i + offset_b]
        assert math.isclose(ta, tb, rel_tol=times_rel_tol, abs_tol=1e-9), \
            f"row {i}: time {ta!r} ({label_a}) vs {tb!r} ({label_b})"
    mismatches = []
    for c in columns:
        assert c in a, f"{label_a} has no column {c!r} (has {sorted(a)[:20]}...)"
        assert c in b, f"{label_b} has no column {c!r} (has {sorted(b)[:20]}...)"
        for i in range(n):
            x, y = a[c][i], b[c][i + offset_b]
            if bits(x) != bits(y):
                mismatches.append((i, c, x, y))
                break
    if mismatches:
        mismatches.sort()
        i, c, x, y = mismatches[0]
        more = ", ".join(f"{cc}@{ii}" for ii, cc, _, _ in mismatches[1:8])
        raise AssertionError(
            f"{len(mismatches)} of {len(columns)} columns differ; first: {c!r} at row {i} (t = {a['time'][i]!r}): "
            f"{x!r} ({label_a}) vs {y!r} ({label_b}), diff {y - x:.3g}" + (f"; also {more}" if more else ""))
    return n


class SsdWriter:
    """Writes a small SSP 1.0 system into a folder: SystemStructure.ssd + resources/<file>.fmu (copied), and
    optionally the .ssp zip of the two. Connector kinds and types come from the FMUs' model descriptions."""

    def __init__(self, name, algorithm="gauss-seidel", order=None, step_size=0.1, stop_time=10.0, set_name=None):
        # set_name: the name of every component's ParameterSet (default "<component>_parameters", as
        # master/systems/make_systems.py writes them); ecos applies only the one set it is told to by name.
        self.set_name = set_name
        self.name, self.algorithm, self.order = name, algorithm, order
        self.step_size, self.stop_time = step_size, stop_time
        self.components = []  # (name, fmu path, {param: value})
        self.connections = []

    def component(self, name, fmu_path, **params):
        self.components.append((name, pathlib.Path(fmu_path), {k.replace("__", "."): v for k, v in params.items()}))
        return self

    def connect(self, a, av, b, bv):
        self.connections.append((a, av, b, bv))
        return self

    def _vars(self):
        from fmpy import read_model_description
        cache = {}
        out = {}
        for name, path, _ in self.components:
            if path not in cache:
                cache[path] = {v.name: v for v in read_model_description(str(path)).modelVariables}
            out[name] = cache[path]
        return out

    def xml(self):
        vars_ = self._vars()
        used = {}
        for a, av, b, bv in self.connections:
            used.setdefault(a, []).append(av)
            used.setdefault(b, []).append(bv)
        o = ['<?xml version="1.0" encoding="UTF-8"?>',
             '<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"'
             ' xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"'
             ' xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"'
             f' xmlns:gos="urn:gos:ssp-execution" version="1.0" name={quoteattr(self.name)}>',
             f'  <ssd:System name={quoteattr(self.name)}>', "    <ssd:Elements>"]
        for name, path, params in self.components:
            o.append(f'      <ssd:Component name={quoteattr(name)} type="application/x-fmu-sharedlibrary"'
                     f' source="resources/{path.name}">')
            o.append("        <ssd:Connectors>")
            for c in list(params) + [c for c in used.get(name, []) if c not in params]:
                # An element of an FMI 3.0 array (`y[2]`) has its array's causality and type.
                v = vars_[name].get(c) or vars_[name][c.split("[")[0]]
                ty = _SSP_TYPE.get(v.type, v.type)
                # SSP 1.0 has no structural kind: an FMI 3.0 structural parameter is a parameter connector.
                kind = "parameter" if v.causality == "structuralParameter" else v.causality
                o.append(f'          <ssd:Connector name={quoteattr(c)} kind="{kind}"><ssc:{ty}/>'
                         "</ssd:Connector>")
            o.append("        </ssd:Connectors>")
            if params:
                o += ["        <ssd:ParameterBindings>", "          <ssd:ParameterBinding>",
                      "            <ssd:ParameterValues>",
                      f'              <ssv:ParameterSet version="1.0" name={quoteattr(self.set_name or name + "_parameters")}>',
                      "                <ssv:Parameters>"]
                for k, val in params.items():
                    ty = _SSP_TYPE.get(vars_[name][k].type, vars_[name][k].type)
                    text = str(val).lower() if isinstance(val, bool) else repr(val) if isinstance(val, float) \
                        else str(val)
                    o.append(f"                  <ssv:Parameter name={quoteattr(k)}><ssv:{ty} value={quoteattr(text)}/>"
                             "</ssv:Parameter>")
                o += ["                </ssv:Parameters>", "              </ssv:ParameterSet>",
                      "            </ssd:ParameterValues>", "          </ssd:ParameterBinding>",
                      "        </ssd:ParameterBindings>"]
            o.append("      </ssd:Component>")
        o += ["    </ssd:Elements>", "    <ssd:Connections>"]
        for a, av, b, bv in self.connections:
            o.append(f"      <ssd:Connection startElement={quoteattr(a)} startConnector={quoteattr(av)}"
                     f" endElement={quoteattr(b)} endConnector={quoteattr(bv)}/>")
        o.append("    </ssd:Connections>")
        order = self.order or [c[0] for c in self.components]
        o += ["    <ssc:Annotations>", '      <ssc:Annotation type="org.gos.execution">',
              f'        <gos:Execution algorithm="{self.algorithm}" order="{",".join(order)}"'
              f' stepSize="{self.step_size!r}"/>', "      </ssc:Annotation>", "    </ssc:Annotations>",
              "  </ssd:System>",
              f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{self.stop_time!r}"/>',
              "</ssd:SystemStructureDescription>"]
        return "\n".join(o) + "\n"

    def write(self, folder):
        """Writes folder/SystemStructure.ssd, folder/resources/*.fmu and folder/<name>.ssp; returns the .ssd path."""
        folder = pathlib.Path(folder)
        (folder / "resources").mkdir(parents=True, exist_ok=True)
        for _, path, _ in self.components:
            dst = folder / "resources" / path.name
            if not dst.exists():
                shutil.copy(path, dst)
        ssd = folder / "SystemStructure.ssd"
        ssd.write_text(self.xml())
        with zipfile.ZipFile(folder / f"{self.name}.ssp", "w", zipfile.ZIP_DEFLATED) as z:
            z.write(ssd, "SystemStructure.ssd")
            for f in sorted((folder / "resources").iterdir()):
                z.write(f, f"resources/{f.name}")
        return ssd

    def ssp_path(self, folder):
        return pathlib.Path(folder) / f"{self.name}.ssp"


def ring_of_passthroughs(n=6, gain=0.9, offset=0.25, fmu_path=None, algorithm="jacobi", stop_time=10.0,
                         step_size=0.1, set_name=None):
    """n Passthrough instances in a ring: p_i.y -> p_{i+1}.u (Real), p_i.flag_out -> p_{i+1}.flag (Boolean),
    p_i.k_out -> p_{i+1}.k (Integer). Gains differ a little per instance so that a wrong wiring shows."""
    fmu_path = fmu_path or test_fmu("Passthrough")
    w = SsdWriter(f"ring{n}", algorithm=algorithm, step_size=step_size, stop_time=stop_time, set_name=set_name)
    for i in range(1, n + 1):
        w.component(f"p{i}", fmu_path, gain=gain + 0.01 * i, offset=offset * (-1) ** i)
    for i in range(1, n + 1):
        j = i % n + 1
        w.connect(f"p{i}", "y", f"p{j}", "u")
        w.connect(f"p{i}", "flag_out", f"p{j}", "flag")
        w.connect(f"p{i}", "k_out", f"p{j}", "k")
    return w


def rename_parameter_sets(ssp_in, ssp_out, set_name):
    """A copy of an .ssp whose every inline ParameterSet is called set_name (for ecos, which applies one named
    set: `init(parameter_set=set_name)`); everything else byte for byte."""
    import re
    with zipfile.ZipFile(ssp_in) as zin, zipfile.ZipFile(ssp_out, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "SystemStructure.ssd":
                text = data.decode()
                text, n = re.subn(r'(<ssv:ParameterSet\b[^>]*\bname=)"[^"]*"', rf'\1"{set_name}"', text)
                data = text.encode()
            zout.writestr(item, data)
    return ssp_out
