#!/usr/bin/env python3
"""A small, independent FMI 2.0 Co-Simulation master on fmpy's FMU2Slave (the cross-check of the Rust
master).

It reads an SSP 1.0 system (`.ssp` zip with SystemStructure.ssd, or a bare `.ssd` whose component sources are
resolved relative to it) with lxml, or runs a single `.fmu`, and executes it the way docs/design.md
§6 describes:

1. instantiate every component, `setupExperiment(startTime, stopTime)` each,
2. `enterInitializationMode` each, apply the SSD's inline parameter bindings (and extra start values),
   read every instance's outputs, then one round per instance of handing the connected values over in
   Initialization Mode (Jacobi: set every instance's inputs, then read every output; Gauss-Seidel: set and
   read instance by instance in the order),
3. `exitInitializationMode` each, read every instance's outputs (the values at the start time),
4. every macro step of size h from t:
   - Gauss-Seidel in the annotated order (`org.gos.execution`): for each component, set its connected inputs
     from the latest outputs, `doStep(t, h)`, get its outputs;
   - Jacobi: set every instance's inputs from the outputs at t, step all, then get all outputs;
   then t = t + h (accumulated, as the Rust master does; `time_grid="multiply"` uses t0 + n*h like fmpy).

Results: a dict `{"time": [...], "comp.var": [...]}` (plain `var` for a single FMU) with a row at the start
time and after every macro step; Booleans are recorded as 0.0/1.0, Integers as floats.

Deliberately written without looking at the Rust master's code paths beyond its documented behaviour, so that
agreement between the two means something. Usable as a module (`simulate(...)`) and from the command line:
`python pymaster.py SYSTEM.ssp --stop-time 10 --output out.csv`.
"""

from __future__ import annotations

import argparse
import csv
import pathlib
import shutil
import tempfile
import zipfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from lxml import etree

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
TYPES = ("Real", "Integer", "Boolean", "String")


class System:
    """A parsed system: components, parameter bindings, connections, execution settings."""

    def __init__(self):
        self.name = ""
        self.components = []  # [(name, fmu_path)]
        self.parameters = {}  # name -> [(var, type, value)]
        self.connections = []  # [(start_comp, start_var, end_comp, end_var)]
        self.algorithm = "jacobi"
        self.order = None
        self.step_size = None
        self.start_time = 0.0
        self.stop_time = None
        self._tmp = None  # a TemporaryDirectory holding an unpacked .ssp

    def close(self):
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None


def _parse_value(ty, text):
    if ty == "Real":
        return float(text)
    if ty == "Integer":
        return int(text)
    if ty == "Boolean":
        if text in ("true", "1"):
            return True
        if text in ("false", "0"):
            return False
        raise ValueError(f"not a Boolean: {text!r}")
    return text


def parse_ssd(ssd_path, base_dir=None):
    """Parses a .ssd file; component sources are resolved against base_dir (default: the .ssd's folder)."""
    ssd_path = pathlib.Path(ssd_path)
    base = pathlib.Path(base_dir) if base_dir else ssd_path.parent
    root = etree.parse(str(ssd_path)).getroot()
    ns = {"ssd": SSD, "ssc": SSC, "ssv": SSV}
    sysel = root.find("ssd:System", ns)
    if sysel is None:
        raise ValueError(f"{ssd_path}: no <ssd:System>")
    s = System()
    s.name = sysel.get("name", "")
    for comp in sysel.findall("ssd:Elements/ssd:Component", ns):
        name = comp.get("name")
        source = comp.get("source")
        if source.startswith("file:"):
            source = source[len("file:"):]
        s.components.append((name, (base / source).resolve()))
        params = []
        for p in comp.findall("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues"
                              "/ssv:ParameterSet/ssv:Parameters/ssv:Parameter", ns):
            for ty in TYPES:
                v = p.find(f"ssv:{ty}", ns)
                if v is not None:
                    params.append((p.get("name"), ty, _parse_value(ty, v.get("value"))))
                    break
            else:
                raise ValueError(f"parameter {name}.{p.get('name')} has no typed value")
        s.parameters[name] = params
    for c in sysel.findall("ssd:Connections/ssd:Connection", ns):
        a, b = c.get("startElement"), c.get("endElement")
        if not a or not b:
            raise ValueError("connections to the system's own connectors are not supported")
        s.connections.append((a, c.get("startConnector"), b, c.get("endConnector")))
    for ann in sysel.findall("ssc:Annotations/ssc:Annotation", ns):
        if ann.get("type") != "org.gos.execution":
            continue
        ex = next(iter(ann), None)
        if ex is None:
            continue
        s.algorithm = ex.get("algorithm", s.algorithm)
        if ex.get("order"):
            s.order = [x.strip() for x in ex.get("order").split(",") if x.strip()]
        if ex.get("stepSize"):
            s.step_size = float(ex.get("stepSize"))
    de = root.find("ssd:DefaultExperiment", ns)
    if de is None:
        de = sysel.find("ssd:DefaultExperiment", ns)
    if de is not None:
        s.start_time = float(de.get("startTime", "0"))
        if de.get("stopTime") is not None:
            s.stop_time = float(de.get("stopTime"))
    return s


def load(path):
    """A System from a .ssp, a .ssd or a single .fmu (one component named after the model)."""
    path = pathlib.Path(path)
    ext = path.suffix.lower()
    if ext == ".ssd":
        return parse_ssd(path)
    if ext == ".ssp":
        tmp = tempfile.TemporaryDirectory(prefix="pymaster_ssp_")
        with zipfile.ZipFile(path) as z:
            z.extractall(tmp.name)
        s = parse_ssd(pathlib.Path(tmp.name) / "SystemStructure.ssd")
        s._tmp = tmp
        return s
    if ext == ".fmu":
        md = read_model_description(str(path))
        s = System()
        s.name = md.modelName
        s.components = [("", path.resolve())]
        s.parameters = {"": []}
        de = md.defaultExperiment
        if de is not None:
            s.start_time = float(de.startTime) if de.startTime is not None else 0.0
            s.stop_time = float(de.stopTime) if de.stopTime is not None else None
            s.step_size = float(de.stepSize) if de.stepSize is not None else None
        return s
    raise ValueError(f"{path}: not a .ssp, .ssd or .fmu")


class _Inst:
    """One instance: its slave, and per base type the output vrs it reads and the inputs it sets."""

    def __init__(self, name, fmu_path, unzip_dir, md):
        self.name = name
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip_dir,
                               modelIdentifier=md.coSimulation.modelIdentifier,
                               instanceName=name or md.modelName)
        # Per type: value references read after each step, and their slots in the value table.
        self.out = {t: ([], []) for t in TYPES[:3]}
        # Per type: input value references and the value-table slots they copy.
        self.inp = {t: ([], []) for t in TYPES[:3]}
        self.str_in = []  # [(vr, source instance, source vr)]

    def var(self, name):
        try:
            return self.vars[name]
        except KeyError:
            raise KeyError(f"component {self.name!r} ({self.md.modelName}) has no variable {name!r}") from None


def _set(slave, ty, vrs, values):
    if ty == "Real":
        slave.setReal(vrs, values)
    elif ty == "Integer":
        slave.setInteger(vrs, values)
    elif ty == "Boolean":
        slave.setBoolean(vrs, values)
    else:
        slave.setString(vrs, values)


def _get(slave, ty, vrs):
    if ty == "Real":
        return slave.getReal(vrs)
    if ty == "Integer":
        return slave.getInteger(vrs)
    return slave.getBoolean(vrs)


def simulate(path, stop_time=None, step_size=None, start_time=None, algorithm=None, order=None,
             record="outputs", start_values=None, time_grid="accumulate"):
    """Runs the system at `path` and returns {"time": [...], column: [...]} (see the module docs).

    record: "outputs" (every output of every instance), "none", or a list of column names ("comp.var").
    start_values: {"comp.var" (or "var" for a single FMU): value}, applied in initialization mode after the
    parameter bindings. algorithm/order/step_size/start_time/stop_time override the system's settings.
    """
    s = load(path)
    insts = []
    unzipped = {}
    try:
        t0 = s.start_time if start_time is None else start_time
        t1 = s.stop_time if stop_time is None else stop_time
        h = s.step_size if step_size is None else step_size
        alg = (s.algorithm if algorithm is None else algorithm).replace("_", "-")
        if t1 is None or h is None:
            raise ValueError("stop time and step size are needed")
        by_name = {}
        for name, fmu in s.components:
            if fmu not in unzipped:
                if not fmu.exists():
                    raise FileNotFoundError(f"component {name}: {fmu} not found")
                unzipped[fmu] = (extract(str(fmu)), read_model_description(str(fmu)))
            d, md = unzipped[fmu]
            inst = _Inst(name, fmu, d, md)
            insts.append(inst)
            by_name[name] = inst

        def full(inst, var):
            return f"{inst.name}.{var}" if inst.name else var

        def resolve(col):
            if "" in by_name:
                return by_name[""], col
            comp, _, var = col.partition(".")
            if comp not in by_name:
                raise KeyError(f"no component {comp!r} (for {col!r})")
            return by_name[comp], var

        # The value table: one slot per (instance, type, vr) that is read.
        slots = {}
        values = []

        def slot(inst, ty, vr):
            key = (inst.name, ty, vr)
            if key not in slots:
                slots[key] = len(values)
                values.append(None)
                inst.out[ty][0].append(vr)
                inst.out[ty][1].append(slots[key])
            return slots[key]

        for a, av, b, bv in s.connections:
            src, dst = by_name[a], by_name[b]
            sv, dv = src.var(av), dst.var(bv)
            if sv.type != dv.type:
                raise TypeError(f"{a}.{av} is {sv.type} but {b}.{bv} is {dv.type}")
            if dv.causality != "input":
                raise TypeError(f"{b}.{bv} is not an input")
            if sv.type == "String":
                dst.str_in.append((dv.valueReference, src, sv.valueReference))
                continue
            k = slot(src, sv.type, sv.valueReference)
            dst.inp[dv.type][0].append(dv.valueReference)
            dst.inp[dv.type][1].append(k)

        columns = []
        if record == "outputs":
            for inst in insts:
                for v in inst.md.modelVariables:
                    if v.causality == "output" and v.type != "String":
                        columns.append((full(inst, v.name), slot(inst, v.type, v.valueReference), v.type))
        elif record != "none":
            for col in record:
                inst, var = resolve(col)
                v = inst.var(var)
                columns.append((col, slot(inst, v.type, v.valueReference), v.type))

        settings = []
        for inst in insts:
            for var, ty, val in s.parameters.get(inst.name, []):
                v = inst.var(var)
                if v.type != ty:
                    raise TypeError(f"parameter {inst.name}.{var} bound as {ty} but is {v.type}")
                settings.append((inst, ty, v.valueReference, val))
        for col, val in (start_values or {}).items():
            inst, var = resolve(col)
            v = inst.var(var)
            settings.append((inst, v.type, v.valueReference, _parse_value(v.type, val) if isinstance(val, str)
                             and v.type != "String" else val))

        if alg == "gauss-seidel":
            names = s.order if order is None else order
            seq = [by_name[n] for n in names] if names else insts
            if sorted(i.name for i in seq) != sorted(i.name for i in insts):
                raise ValueError(f"order {names} does not name every component exactly once")
        elif alg == "jacobi":
            seq = insts
        else:
            raise ValueError(f"unknown algorithm {alg!r}")

        for inst in insts:
            inst.slave.instantiate()
        for inst in insts:
            inst.slave.setupExperiment(startTime=t0, stopTime=t1)
        for inst in insts:
            inst.slave.enterInitializationMode()
        for inst, ty, vr, val in settings:
            _set(inst.slave, ty, [vr], [val])

        def get_outputs(inst):
            for ty, (vrs, ks) in inst.out.items():
                if vrs:
                    for k, x in zip(ks, _get(inst.slave, ty, vrs)):
                        values[k] = x

        def set_inputs(inst):
            for ty, (vrs, ks) in inst.inp.items():
                if vrs:
                    _set(inst.slave, ty, vrs, [values[k] for k in ks])
            for vr, src, svr in inst.str_in:
                inst.slave.setString([vr], src.slave.getString([svr]))

        # Connected inputs are handed over in Initialization Mode: after one read of every output, one
        # round per instance (as libcosim and ecos do), in the algorithm's pattern.
        for inst in insts:
            get_outputs(inst)
        for _ in insts:
            if alg == "gauss-seidel":
                for inst in seq:
                    set_inputs(inst)
                    get_outputs(inst)
            else:
                for inst in insts:
                    set_inputs(inst)
                for inst in insts:
                    get_outputs(inst)
        for inst in insts:
            inst.slave.exitInitializationMode()
        for inst in insts:
            get_outputs(inst)

        result = {"time": []}
        for col, _, _ in columns:
            result[col] = []

        def sample(t):
            result["time"].append(t)
            for col, k, ty in columns:
                x = values[k]
                result[col].append(float(x))

        t = t0
        n = 0
        sample(t)
        eps = h * 1e-9
        while t < t1 - eps:
            if alg == "gauss-seidel":
                for inst in seq:
                    set_inputs(inst)
                    inst.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                    get_outputs(inst)
            else:
                for inst in insts:
                    set_inputs(inst)
                for inst in insts:
                    inst.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                for inst in insts:
                    get_outputs(inst)
            n += 1
            t = t0 + n * h if time_grid == "multiply" else t + h
            sample(t)
        for inst in insts:
            inst.slave.terminate()
        return result
    finally:
        for inst in insts:
            try:
                inst.slave.freeInstance()
            except Exception:
                pass
        for d, _ in unzipped.values():
            shutil.rmtree(d, ignore_errors=True)
        s.close()


def write_csv(result, path):
    """Writes a result in the Rust master's CSV convention: `time` first, quoted names, repr floats."""
    cols = list(result)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, quoting=csv.QUOTE_NONNUMERIC)
        w.writerow(cols)
        for row in zip(*(result[c] for c in cols)):
            w.writerow([float(x) for x in row])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file")
    ap.add_argument("--start-time", type=float)
    ap.add_argument("--stop-time", type=float)
    ap.add_argument("--step-size", type=float)
    ap.add_argument("--algorithm", choices=["jacobi", "gauss-seidel"])
    ap.add_argument("--order")
    ap.add_argument("--record", default="outputs")
    ap.add_argument("--output", default="pymaster.csv")
    a = ap.parse_args()
    record = a.record if a.record in ("outputs", "none") else a.record.split(",")
    r = simulate(a.file, stop_time=a.stop_time, step_size=a.step_size, start_time=a.start_time,
                 algorithm=a.algorithm, order=a.order.split(",") if a.order else None, record=record)
    write_csv(r, a.output)


if __name__ == "__main__":
    main()
