"""The master on FMI 3.0 Co-Simulation FMUs (the C test FMUs of tests/test_fmu3_c) against fmpy.simulate_fmu,
at every step: every variable type, arrays element by element under fmpy's names, a structural parameter,
terminateSimulation and Discard; what the master refuses (clocks) and malformed descriptions and binaries, one
`error:` line each; FMI 3.0 components in SSP systems beside FMI 2.0 ones, and `--replace` by an FMI 3.0 FMU."""

from __future__ import annotations

import re
import shutil
import subprocess
import zipfile

import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException

import xcheck
from test_wheel import json_py, venv  # noqa: F401  (the fixture)

# Small values for the wide integer types, so that this file's float comparisons are exact (the defaults at
# the ends of the 64-bit ranges: test_fmi3_int64.py, compared as text).
FIT = {"p_UInt32": 7, "p_Int64": -3, "u_Int64": 5, "p_UInt64": 11, "u_UInt64": 2}
# Inputs other than their start values, so that the master's set calls of each type count.
INPUTS = {"u_Float32": 1.25, "u_Float64": -0.5, "u_Int8": -7, "u_UInt8": 9, "u_Int16": -300, "u_UInt16": 7,
          "u_Int32": 123456, "u_UInt32": 99, "u_Boolean": True, "u_Enumeration": 1}


def _start_args(values):
    return [a for k, v in values.items() for a in ("--start-value", f"{k}={str(v).lower()}")]


def test_every_type_and_array_as_fmpy(tmp_path):
    """Every output of AllTypes3 (Float32/64, Int8..UInt64, Boolean, Enumeration, a vector, a 2x3 matrix, an
    array sized by the structural parameter n_dyn): the same columns as fmpy's (arrays split row-major as
    `y_mat[1,2]`) and the same bits at every step (FMI 3.0 section 2.4.7: fmi3Get<Type> of whole arrays)."""
    fmu = xcheck.test_fmu3("AllTypes3")
    starts = {**FIT, **INPUTS}
    ours = xcheck.master_simulate(fmu, tmp_path / "a.csv", *_start_args(starts), "-q")
    theirs = xcheck.flat_columns(simulate_fmu(str(fmu), start_values=starts))
    assert list(ours) == ["time", *[c for c in ours if c != "time"]]
    assert sorted(ours) == sorted(theirs), (sorted(ours), sorted(theirs))
    assert [f"y_dyn[{i}]" for i in range(1, 5)] == [c for c in ours if c.startswith("y_dyn")]
    assert len(ours["time"]) == len(theirs["time"]) == 11
    xcheck.assert_bit_identical(ours, theirs, [c for c in ours if c != "time"], "master", "fmpy")
    # The values reached the FMU: y = u + p*n in the type's arithmetic (UInt8 wraps around).
    assert ours["y_Int8"][:3] == [-7.0, -107.0, 49.0] and ours["y_UInt8"][1] == (9 + 200) % 256


def test_isolated_instance_makes_the_fmi3_calls(tmp_path):
    """--isolate all: the child process makes the same FMI 3.0 calls, the same bytes."""
    fmu = xcheck.test_fmu3("AllTypes3")
    args = [*_start_args(FIT), "-q"]
    xcheck.run_master(["simulate", fmu, "-o", tmp_path / "in.csv", *args])
    xcheck.run_master(["simulate", fmu, "-o", tmp_path / "iso.csv", "--isolate", "all", *args])
    assert (tmp_path / "in.csv").read_bytes() == (tmp_path / "iso.csv").read_bytes()


def _dyn(columns, prefix="y_dyn["):
    return [c for c in columns if c.startswith(prefix)]


def test_structural_parameter_resizes_the_array(tmp_path):
    """n_dyn = 7 as a start value: the master sets it in Configuration Mode before initialization (FMI 3.0
    sections 2.3.2 and 2.3.3; AllTypes3 refuses it in any other state) and y_dyn, whose <Dimension
    valueReference="210"> names n_dyn (section 2.4.7.1), has seven columns with y_dyn[i] = i*time at every row.
    fmpy 0.3.32 cannot referee the new size: fmpy/simulation.py never calls enterConfigurationMode and sizes
    arrays by the structural parameters' start values. So fmpy referees the start size
    (test_every_type_and_array_as_fmpy) and, here, every column the size leaves alone; the seven columns are
    checked against the C FMU's formula. In process and isolated (the child configures its instance too)."""
    fmu = xcheck.test_fmu3("AllTypes3")
    starts = {**FIT, **INPUTS}
    ours = xcheck.master_simulate(fmu, tmp_path / "a.csv", *_start_args({**starts, "n_dyn": 7}), "-q")
    assert _dyn(ours) == [f"y_dyn[{i}]" for i in range(1, 8)]
    assert len(ours["time"]) == 11
    # The FMU's time sums its steps (0.1 + 0.1 + 0.1 is not 0.3): y_dyn[1] is that time, y_dyn[i] = i*y_dyn[1].
    assert ours["y_dyn[1]"] == pytest.approx(ours["time"], abs=1e-12)
    for i in range(2, 8):
        assert ours[f"y_dyn[{i}]"] == [i * t for t in ours["y_dyn[1]"]], i
    theirs = xcheck.flat_columns(simulate_fmu(str(fmu), start_values=starts))
    same = [c for c in theirs if c != "time" and not c.startswith("y_dyn[")] + _dyn(theirs)
    assert len(_dyn(theirs)) == 4
    xcheck.assert_bit_identical(ours, theirs, same, "master", "fmpy")
    # `--set` is `--start-value`'s other name.
    xcheck.run_master(["simulate", fmu, "-o", tmp_path / "iso.csv", "--isolate", "all",
                       *_start_args(starts), "--set", "n_dyn=7", "-q"])
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "iso.csv").read_bytes()
    # `info` shows the description's size and says where it comes from.
    info = xcheck.run_master(["info", fmu]).stdout
    assert "Array y_dyn: 4 elements from the structural parameter n_dyn" in info, info


@pytest.mark.parametrize("value, why", [
    ("0", "below its minimum 1"),
    ("1001", "above its maximum 1000"),
    ("-1", "outside the range of UInt64"),
])
def test_structural_value_that_does_not_fit_is_one_line(tmp_path, value, why):
    """n_dyn is UInt64 with min="1" max="1000": a value outside is one error naming the FMU, the variable and the
    value, and nothing runs."""
    fmu = xcheck.test_fmu3("AllTypes3")
    p = xcheck.run_master(["simulate", fmu, "-o", tmp_path / "a.csv", "--start-value", f"n_dyn={value}"],
                          check=False)
    line = xcheck.one_error_line(p)
    assert "AllTypes3.fmu" in line and f"n_dyn = {value}" in line and why in line, line
    assert not (tmp_path / "a.csv").exists()


def _structural_system(tmp_path, n_dyn, element):
    """AllTypes3 with n_dyn bound by an SSP parameter binding, y_dyn[element] connected to a Passthrough."""
    w = xcheck.SsdWriter("sized", algorithm="jacobi", step_size=0.1, stop_time=1.0)
    w.component("a", xcheck.test_fmu3("AllTypes3"), **FIT, n_dyn=n_dyn)
    w.component("p", xcheck.test_fmu("Passthrough"), gain=1.0, offset=0.0)
    w.connect("a", f"y_dyn[{element}]", "p", "u")
    w.write(tmp_path)
    return w.ssp_path(tmp_path)


def test_ssp_parameter_binding_resizes_the_array(tmp_path):
    """An SSP parameter binding of n_dyn (SSP 1.0 section 5.3.5, set as a start value) sizes y_dyn as --start-value
    does, and a connection to its seventh element carries 7*time; a connection to an element the binding leaves
    out is one error naming the file, the component and the variable."""
    r = xcheck.master_simulate(_structural_system(tmp_path, 7, 7), tmp_path / "s.csv", "--record", "all", "-q")
    assert _dyn(r, "a.y_dyn[") == [f"a.y_dyn[{i}]" for i in range(1, 8)]
    # Jacobi: the input at a row is the source's output one row before (at the start, the output at the start).
    assert r["p.u"] == [r["a.y_dyn[7]"][0]] + r["a.y_dyn[7]"][:-1]
    assert r["a.y_dyn[7]"] == [7 * t for t in r["a.y_dyn[1]"]]
    assert r["a.y_dyn[1]"] == pytest.approx(r["time"], abs=1e-12)
    p = xcheck.run_master(["simulate", _structural_system(tmp_path / "bad", 2, 4), "-o", tmp_path / "b.csv"],
                          check=False)
    line = xcheck.one_error_line(p)
    assert "component a (FMU AllTypes3)" in line and "y_dyn[4]" in line and "n_dyn = 2" in line, line


def test_python_simulate_and_system_resize_the_array(venv, tmp_path):
    """The package's `simulate(start_values={"n_dyn": 7})` has the seven y_dyn fields (y_dyn[i] = i*time, the C
    FMU's formula: fmpy cannot configure, see test_structural_parameter_resizes_the_array) and the other fields
    of fmpy's run bit for bit; a `System` restores a snapshot of the resized arrays, and n_dyn set after
    initialization is one error naming FMU, variable and value (FMI 3.0 section 2.4.7.4)."""
    r = json_py(venv, """
        import json, sys, numpy as np, fmpy, gos_fmi
        path = sys.argv[1]
        ours = gos_fmi.simulate(path, start_values={"n_dyn": 7})
        ref = fmpy.simulate_fmu(path)
        dyn = [n for n in ours.dtype.names if n.startswith("y_dyn[")]
        formula = all(np.array_equal(ours[f"y_dyn[{i}]"], i * ours["y_dyn[1]"]) for i in range(1, 8))
        others = [n for n in ref.dtype.names if n not in ("time", "y_dyn") and ref[n].ndim == 1]
        same = all(np.array([float(x) for x in ours[n]]).tobytes() == np.array([float(x) for x in ref[n]]).tobytes()
                   for n in others)
        with gos_fmi.System(path, stop_time=1.0, start_values={"n_dyn": 7}) as s:
            s.initialize()
            s.step()
            state = s.save_state()
            s.step()
            end = [float(x) for x in s.get_values(["y_dyn[7]"])]
            s.restore_state(state)
            s.step()
            again = [float(x) for x in s.get_values(["y_dyn[7]"])]
            try:
                s.set_values({"n_dyn": 9})
                late = ""
            except Exception as e:
                late = str(e)
        print(json.dumps({"dyn": dyn, "formula": formula, "same": same, "others": len(others),
                          "end": end, "again": again, "late": late}))
    """, xcheck.test_fmu3("AllTypes3"), cwd=tmp_path)
    assert r["dyn"] == [f"y_dyn[{i}]" for i in range(1, 8)], r
    assert r["formula"] and r["same"] and r["others"] > 10, r
    assert r["end"] == r["again"] == [pytest.approx(7 * 0.2, abs=1e-12)], r
    assert "AllTypes3.fmu" in r["late"] and "n_dyn = 9" in r["late"], r


def test_terminate_simulation_as_fmpy(tmp_path):
    """Terminate3 sets terminateSimulation on the step reaching t = 0.5 (FMI 3.0 section 4.2.1): the run ends
    there with exit status 0 and fmpy's rows."""
    fmu = xcheck.test_fmu3("Terminate3")
    p = xcheck.run_master(["simulate", fmu, "-o", tmp_path / "t.csv"])
    assert "Terminate3 ended the simulation at t = 0.5 (fmi3DoStep returned terminateSimulation = true)" \
        in p.stderr, p.stderr
    ours = xcheck.read_csv(tmp_path / "t.csv")
    theirs = xcheck.flat_columns(simulate_fmu(str(fmu)))
    assert len(ours["time"]) == len(theirs["time"]) == 6 and ours["time"][-1] == 0.5
    xcheck.assert_bit_identical(ours, theirs, ["x"], "master", "fmpy")


def test_discard_ends_the_run_as_fmpy(tmp_path):
    """Discard3 returns fmi3Discard on its sixth step: fmpy stops with an exception, the master with exit
    status 1, one error line naming the call, and the rows before it, which are fmpy's up to t = 0.5."""
    fmu = xcheck.test_fmu3("Discard3")
    with pytest.raises(FMICallException, match="fmi3DoStep failed with status 2"):
        simulate_fmu(str(fmu))
    p = xcheck.run_master(["simulate", fmu, "-o", tmp_path / "d.csv", "-q"], check=False)
    line = xcheck.one_error_line(p)
    assert "Discard3: fmi3DoStep returned fmi3Discard at t = 0.5" in line, line
    ours = xcheck.read_csv(tmp_path / "d.csv")
    theirs = xcheck.flat_columns(simulate_fmu(str(fmu), stop_time=0.5))
    # --verbose shows what the FMU logged through fmi3LogMessageCallback, with FMI 3.0's status name.
    v = xcheck.run_master(["simulate", fmu, "-o", tmp_path / "v.csv", "-v"], check=False)
    assert "[Discard3] fmi3Discard logEvents: fmi3DoStep: discarded" in v.stderr, v.stderr
    assert len(ours["time"]) == len(theirs["time"]) == 6 and ours["time"][-1] == 0.5
    xcheck.assert_bit_identical(ours, theirs, ["x"], "master", "fmpy")


def test_clock_is_refused_at_load(tmp_path):
    """Clock3 declares a Clock (FMI 3.0 section 2.4.7.5): one line naming the feature, the file and line."""
    p = xcheck.run_master(["simulate", xcheck.test_fmu3("Clock3"), "-o", tmp_path / "c.csv"], check=False)
    line = xcheck.one_error_line(p)
    assert re.search(r"Clock3\.fmu/modelDescription\.xml:\d+: variable tick: Clock variables are not supported",
                     line), line
    assert not (tmp_path / "c.csv").exists()


@pytest.mark.parametrize("interface, feature", [
    ('<ScheduledExecution modelIdentifier="Discard3"/>', "FMI 3.0 Scheduled Execution is not supported"),
])
def test_scheduled_execution_only_is_refused(tmp_path, interface, feature):
    """An FMU with neither <CoSimulation> nor <ModelExchange> (FMI 3.0 section 5 only): one line naming the
    feature and file (Model Exchange only FMUs run: test_model_exchange3.py)."""
    fmu = _with_xml(xcheck.test_fmu3("Discard3"), tmp_path / "Other.fmu",
                    lambda t: re.sub(r"<CoSimulation [^>]*/>", interface, t))
    p = xcheck.run_master(["simulate", fmu, "-o", tmp_path / "o.csv"], check=False)
    line = xcheck.one_error_line(p)
    assert "Other.fmu/modelDescription.xml:" in line and feature in line, line


def _with_xml(src, dst, edit):
    """A copy of the FMU src whose modelDescription.xml is edit(text)."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item)
            if item.filename == "modelDescription.xml":
                new = edit(data.decode())
                assert new != data.decode(), "the edit changed nothing"
                data = new.encode()
            zout.writestr(item, data)
    return dst


def _line_of(text, needle):
    return next(i for i, l in enumerate(text.splitlines(), 1) if needle in l)


@pytest.mark.parametrize("case, edit, needle, message", [
    ("missing attribute", lambda t: t.replace('name="y_Int8" valueReference="33"', 'name="y_Int8"'),
     'name="y_Int8"', "has no attribute valueReference"),
    ("bad type", lambda t: t.replace('<Int8 name="p_Int8" valueReference="31" causality="parameter" '
                                     'variability="fixed" start="-100"/>',
                                     '<Int8 name="p_Int8" valueReference="31" causality="parameter" '
                                     'variability="fixed" start="300"/>'),
     'name="p_Int8"', "300 is outside the range of Int8"),
    ("bad dimension reference", lambda t: t.replace('<Dimension valueReference="210"/>',
                                                    '<Dimension valueReference="23"/>'),
     'name="y_dyn"', 'Dimension valueReference="23"> names no structural parameter'),
])
def test_malformed_description_is_one_line(tmp_path, case, edit, needle, message):
    """Malformed FMI 3.0 descriptions (section 2.4): one error line naming the file and the line."""
    fmu = _with_xml(xcheck.test_fmu3("AllTypes3"), tmp_path / "Bad.fmu", edit)
    with zipfile.ZipFile(fmu) as z:
        line_no = _line_of(z.read("modelDescription.xml").decode(), needle)
    p = xcheck.run_master(["info", fmu], check=False)
    line = xcheck.one_error_line(p)
    assert f"Bad.fmu/modelDescription.xml:{line_no}:" in line and message in line, (case, line)


def test_binary_lacking_a_function_is_one_line(tmp_path):
    """A binary without fmi3DoStep (FMI 3.0 section 4.2.1 requires it of a Co-Simulation FMU): one error line
    naming the binary and the function."""
    cc = shutil.which("cc") or shutil.which("gcc")
    assert cc, "a C compiler (cc) is needed, as for `cargo xtask fmus`"
    src = tmp_path / "lacking.c"
    src.write_text('const char *fmi3GetVersion(void) { return "3.0"; }\n')
    so = tmp_path / "AllTypes3.so"
    subprocess.run([cc, "-shared", "-fPIC", "-o", so, src], check=True, timeout=120)
    fmu = tmp_path / "Lacking.fmu"
    with zipfile.ZipFile(xcheck.test_fmu3("AllTypes3")) as zin, zipfile.ZipFile(fmu, "w") as zout:
        for item in zin.infolist():
            data = so.read_bytes() if item.filename.endswith(".so") else zin.read(item)
            zout.writestr(item, data)
    p = xcheck.run_master(["simulate", fmu, "-o", tmp_path / "l.csv"], check=False)
    line = xcheck.one_error_line(p)
    assert "Lacking.fmu" in line and "binaries/x86_64-linux/AllTypes3.so" in line and "fmi3" in line, line


def _mixed_system(tmp_path):
    """Passthrough (FMI 2.0) and AllTypes3 (FMI 3.0) connected both ways, element by element."""
    w = xcheck.SsdWriter("mixed", algorithm="jacobi", step_size=0.1, stop_time=1.0)
    w.component("a", xcheck.test_fmu3("AllTypes3"), **FIT)
    w.component("p", xcheck.test_fmu("Passthrough"), gain=2.0, offset=0.25)
    w.connect("a", "y_vec[2]", "p", "u")
    w.connect("p", "y", "a", "u_Float64")
    w.connect("p", "k_out", "a", "u_Int32")
    w.connect("a", "y_Boolean", "p", "flag")
    w.write(tmp_path)
    return w.ssp_path(tmp_path)


def test_system_mixing_fmi2_and_fmi3(tmp_path):
    """An SSP system of an FMI 2.0 and an FMI 3.0 component: each connection carries the right array element
    and type; AllTypes3's own outputs are those of fmpy's run with the same inputs (y = u + p*n)."""
    ssp = _mixed_system(tmp_path)
    r = xcheck.master_simulate(ssp, tmp_path / "m.csv", "--record", "all", "-q")
    n = len(r["time"])
    assert n == 11
    # Jacobi: an input recorded at a row is the one the step to that row used, the source's output one row
    # before (at the start, the output at the start).
    for src, dst in [("a.y_vec[2]", "p.u"), ("p.y", "a.u_Float64"), ("p.k_out", "a.u_Int32"),
                     ("a.y_Boolean", "p.flag")]:
        assert r[dst] == [r[src][max(i - 1, 0)] for i in range(n)], (src, dst, r[src], r[dst])
    assert r["a.y_vec[2]"][:3] == [-2.25, -2.25 + 0.1, -2.25 + 0.1 * 2]
    assert r["p.y"] == [2.0 * u + 0.25 for u in r["p.u"]]
    assert r["a.y_Float64"] == [u + 0.1 * i for i, u in enumerate(r["a.u_Float64"])]
    assert r["a.y_Boolean"][:4] == [1.0, 0.0, 1.0, 0.0]


def test_replace_by_an_fmi3_fmu(tmp_path):
    """--replace a=Terminate3.fmu in a system: the FMI 3.0 FMU takes the component's place (its connections kept)
    and ends the run at t = 0.5 as when simulated alone."""
    w = xcheck.SsdWriter("rep", algorithm="gauss-seidel", step_size=0.1, stop_time=1.0)
    w.component("a", xcheck.test_fmu("Decay"))
    w.component("p", xcheck.test_fmu("Passthrough"))
    w.connect("a", "x", "p", "u")
    w.write(tmp_path)
    p = xcheck.run_master(["simulate", w.ssp_path(tmp_path), "--replace",
                           f"a={xcheck.test_fmu3('Terminate3')}", "--record", "a.x,p.y", "-o", tmp_path / "r.csv"])
    assert "a ended the simulation at t = 0.5" in p.stderr, p.stderr
    r = xcheck.read_csv(tmp_path / "r.csv")
    assert r["time"] == pytest.approx([0.0, 0.1, 0.2, 0.3, 0.4, 0.5], abs=1e-12)
    assert r["a.x"] == pytest.approx(r["time"], abs=1e-12)
    # Gauss-Seidel, a first: p's input is a's output of the same step; p does not step after a's last.
    assert r["p.y"][1:-1] == r["a.x"][1:-1] and r["p.y"][-1] == r["p.y"][-2]
