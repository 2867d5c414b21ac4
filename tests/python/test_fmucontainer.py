"""The paper's systems packed into one FMU by `fmucontainer` (PyPI `fmu-manipulation-toolbox`), run in fmpy and in
our master, against the same system run by our master from its `.ssp`.

What `fmucontainer` does (read from its source, version 2.0): from a description (CSV, JSON or SSP) it writes an FMI
2.0 Co-Simulation FMU whose binary is the toolbox's prebuilt `container.so` and whose `resources/` hold the embedded
FMUs and a `container.txt` (step size, links, start values). At run time the container loads every embedded FMU
with its own loader, steps them at its internal step size, and copies each link through a local variable named
`<fmu>.<port>` (so an exposed output must be named otherwise). With `sequential` the embedded FMUs step one after
the other in the order of the description, each getting the outputs the previous ones just computed: Gauss-Seidel,
the order of our SSDs' `org.gos.execution` annotation. Its SSP reader takes only components and connections: it
ignores the SSD's parameter bindings and exposes no outputs, and does not take `sequential`. So the test writes the
JSON description itself: one entry per SSD component (`path` maps the instances to the shared FMU file), the SSD's
connections as links, the SSD's parameter bindings as the container's start values, every component output exposed
as `<component>_<variable>`, and runs the real `fmucontainer` command line on it.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest
from fmpy import read_model_description, simulate_fmu

import pymaster
import xcheck

STOP = 60.0
DIRECT = ["wheeled_direct", "hand_direct"]
FRAMEWORK = ["wheeled_framework", "wheeled_primitives", "hand_framework"]


def _value_text(ty, value):
    if ty == "Boolean":
        return "true" if value else "false"
    return repr(value) if ty == "Real" else str(value)


def build_container(name, work):
    """`fmucontainer` on a JSON description of target/ssp/<name>.ssp; returns the container's path and the map
    container output -> column of the master's result of the .ssp."""
    system = pymaster.load(xcheck.ssp(name))
    try:
        order = system.order or [c for c, _ in system.components]
        assert system.algorithm == "gauss-seidel", system.algorithm
        sources = dict(system.components)
        paths, columns, outputs = {}, {}, []
        for comp in order:
            shutil.copy(sources[comp], work / sources[comp].name)
            paths[f"{comp}.fmu"] = sources[comp].name
            for v in read_model_description(str(sources[comp])).modelVariables:
                if v.causality == "output":
                    outputs.append([f"{comp}.fmu", v.name, f"{comp}_{v.name}"])
                    columns[f"{comp}_{v.name}"] = f"{comp}.{v.name}"
        description = {
            "name": f"{name}.fmu",
            "step_size": system.step_size,
            "sequential": True,
            "auto_link": False,
            "auto_input": False,
            "auto_output": False,
            "fmu": [f"{c}.fmu" for c in order],
            "path": paths,
            "link": [[f"{a}.fmu", av, f"{b}.fmu", bv] for a, av, b, bv in system.connections],
            "start": [[f"{c}.fmu", var, _value_text(ty, val)]
                      for c, params in system.parameters.items() for var, ty, val in params],
            "output": outputs,
        }
    finally:
        system.close()
    (work / f"{name}.json").write_text(json.dumps(description, indent=1))
    p = subprocess.run([sys.executable, "-m", "fmu_manipulation_toolbox.cli.fmucontainer",
                        "-container", f"{name}.json", "-fmu-directory", str(work)],
                       capture_output=True, text=True, timeout=300)
    container = work / f"{name}.fmu"
    assert p.returncode == 0 and container.is_file(), f"fmucontainer failed ({p.returncode}):\n{p.stdout}\n{p.stderr}"
    return container, columns, system.step_size


def run_fmpy(container, step, columns):
    r = simulate_fmu(str(container), stop_time=STOP, step_size=step, output_interval=step, output=list(columns))
    return {"time": list(r["time"]), **{columns[c]: list(r[c]) for c in columns}}


def check_system(name, tmp_path):
    container, columns, step = build_container(name, tmp_path)
    _compare(name, container, columns, step, tmp_path)


def _compare(name, container, columns, step, tmp_path):
    reference = xcheck.master_simulate(xcheck.ssp(name), tmp_path / "system.csv", "--stop-time", STOP, "-q")
    ours = xcheck.master_simulate(container, tmp_path / "container.csv", "--stop-time", STOP,
                                  "--step-size", step, "-q")
    ours = {"time": ours["time"], **{columns[c]: ours[c] for c in columns}}
    fmpy = run_fmpy(container, step, columns)
    cols = sorted(columns.values())
    assert len(reference["time"]) == len(ours["time"]) == len(fmpy["time"]) == round(STOP / step) + 1
    xcheck.assert_bit_identical(reference, ours, cols, "system (master)", "container (master)")
    xcheck.assert_bit_identical(reference, fmpy, cols, "system (master)", "container (fmpy)")


@pytest.mark.parametrize("name", DIRECT)
def test_direct_system_in_a_container(name, tmp_path):
    check_system(name, tmp_path)


@pytest.mark.parametrize("name", FRAMEWORK)
def test_framework_system_in_a_container(name, tmp_path):
    """The container initializes its embedded FMUs without handing values over its links in Initialization Mode
    (Pre sees Post's p = 0 there and keeps its start value: issue 11 item 10), while our master hands connected
    values over before the exit (SSP 1.0 5.3.5: a connected input equals its source from the start). So the
    container's first row differs where an output is computed from a connected input at the start (Post's
    `state`, Pre's `xC`); fmpy and our master still run the container bit for bit alike. In the wheeled systems
    every later row equals the system's; in hand_framework the controllers average their first inputs
    (`s4avg` = 20), so the different start values carry on once learning starts (row 6)."""
    container, columns, step = build_container(name, tmp_path)
    reference = xcheck.master_simulate(xcheck.ssp(name), tmp_path / "system.csv", "--stop-time", STOP, "-q")
    ours = xcheck.master_simulate(container, tmp_path / "container.csv", "--stop-time", STOP,
                                  "--step-size", step, "-q")
    ours = {"time": ours["time"], **{columns[c]: ours[c] for c in columns}}
    fmpy = run_fmpy(container, step, columns)
    cols = sorted(columns.values())
    assert len(reference["time"]) == len(ours["time"]) == len(fmpy["time"]) == round(STOP / step) + 1
    xcheck.assert_bit_identical(ours, fmpy, cols, "container (master)", "container (fmpy)")
    first = {c for c in cols if reference[c][0] != ours[c][0]}
    assert first and first <= {c for c in cols if c.startswith(("post.state", "pre.xC", "ctrl"))}, first
    upto = len(reference["time"]) if name.startswith("wheeled") else 6
    later = {"time": reference["time"][1:upto], **{c: reference[c][1:upto] for c in cols}}
    xcheck.assert_bit_identical(later, {"time": ours["time"][1:upto], **{c: ours[c][1:upto] for c in cols}},
                                cols, "system (master)", "container (master)")
