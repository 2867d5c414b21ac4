"""The same .ssp in Jacobi mode in four masters: the Rust master (`--algorithm jacobi`), pymaster.py (fmpy),
libcosimpy 0.0.6 (libcosim) and ecospy 0.7.2 (ecos). All four agree bit for bit at every macro step.

What each tool really does (read from their Python sources in site-packages and checked by the tests below):

- libcosimpy: `CosimExecution.from_ssp_file(ssp, step_size)` takes the step in integer nanoseconds (0.1 s =
  10**8 ns) and parses the SSD itself, including the inline ParameterBindings (Real, Integer, Boolean, String).
  Its fixed-step algorithm is Jacobi: all slaves step (in parallel threads) from the values at t, then the
  connections are transferred. It ignores our org.gos.execution annotation, so it cannot run Gauss-Seidel. The
  execution initializes on the first step call (setupExperiment, start values, initialization mode, exit, then
  one transfer of the post-initialization outputs to the inputs). Time points are integer nanoseconds.
  Observers: the last-value observer gives the values after the latest step (used here, one step at a time).
  The time-series observer's sample of step 0 is the state after initialization (= the other masters' first
  row). Quirk of the wrapper: `CosimObserver.__time_series_samples` trims the returned lists by
  `sample_count - step_numbers.count(0)`, counting the genuine sample of step 0 as an unused slot, so a request
  that includes step 0 loses its LAST sample (and a request for step 0 alone returns nothing); the first sample
  is not shifted. `test_libcosim_time_series_offset` pins this down.
- ecospy: `EcosSimulation(ssp_path=..., step_size=h)` (seconds, double), `init(start_time, parameter_set)`,
  `step()`. Its algorithm is Jacobi as well (each step: every instance steps, then all connections are
  transferred). Variables are named `component::variable`. It applies at most ONE parameter set, chosen by name
  in `init(parameter_set=NAME)`, to every component that has a set of that name; with no name it applies none.
  make_systems.py names each component's set `<component>_parameters`, so for ecos the test runs a copy of the
  .ssp whose sets are all renamed to one name (`xcheck.rename_parameter_sets`); `test_ecos_parameter_sets`
  shows the difference. Time is accumulated as t + h in doubles (0.30000000000000004 after 3 steps of 0.1).
  Needs libtbb.so.12 on the host (Debian: libtbb12).
"""

import math
import pathlib

import pytest
from fmpy import read_model_description

import pymaster
import xcheck

NS = 1_000_000_000


def _types(sspf):
    """{"comp.var": (type, vr, causality)} of every variable of every component of the system."""
    s = pymaster.load(sspf)
    try:
        out = {}
        for comp, fmu in s.components:
            for v in read_model_description(str(fmu)).modelVariables:
                out[f"{comp}.{v.name}"] = (v.type, v.valueReference, v.causality)
        return out
    finally:
        s.close()


def _outputs(sspf):
    return [c for c, (ty, _, caus) in _types(sspf).items() if caus == "output" and ty != "String"]


def run_libcosim(sspf, h, n_steps, columns, series=False):
    """libcosim: {"time", column: [...]} with the state after initialization and after each of n_steps steps.
    With series, also returns the time-series observer's retrieval from step 0 (see the module docs)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    h_ns = round(h * NS)
    assert abs(h_ns / NS - h) < 1e-15, f"h = {h} is not a whole number of nanoseconds"
    ex = CosimExecution.from_ssp_file(str(sspf), step_size=h_ns)
    idx = {(s.name.decode() if isinstance(s.name, bytes) else s.name): s.index for s in ex.slave_infos()}
    types = _types(sspf)
    last = CosimObserver.create_last_value()
    ex.add_observer(last)
    ts = CosimObserver.create_time_series() if series else None
    if ts:
        ex.add_observer(ts)
    plan = []  # (column, slave, vr, type)
    for c in columns:
        comp, _, var = c.partition(".")
        ty, vr, _ = types[c]
        plan.append((c, idx[comp], vr, ty))
        if ts and ty in ("Real", "Integer"):
            ts.start_time_series(idx[comp], vr, CosimVariableType.REAL if ty == "Real" else CosimVariableType.INTEGER)
    getter = {"Real": last.last_real_values, "Integer": last.last_integer_values,
              "Boolean": last.last_boolean_values}
    # Group the reads: one call per slave and type.
    groups = {}
    for j, (c, si, vr, ty) in enumerate(plan):
        groups.setdefault((si, ty), []).append((j, vr))
    out = {"time": []}
    for c in columns:
        out[c] = []
    row = [0.0] * len(plan)

    def sample():
        for (si, ty), items in groups.items():
            vals = getter[ty](si, [vr for _, vr in items])
            for (j, _), x in zip(items, vals):
                row[j] = float(x)
        for (c, *_), x in zip(plan, row):
            out[c].append(x)
        out["time"].append(ex.status().current_time / NS)

    for k in range(n_steps):
        assert ex.step(1), f"libcosim step {k + 1} failed: {ex.status()}"
        if k == 0:
            first = None
            if ts:
                # The state after initialization, i.e. at step 0 (see the module docs for why count 2).
                first = {c: ts.time_series_real_samples(si, vr, 0, 2) if ty == "Real" else
                         ts.time_series_integer_samples(si, vr, 0, 2)
                         for c, si, vr, ty in plan if ty in ("Real", "Integer")}
        sample()
    if not ts:
        return out
    retrieved = {c: ts.time_series_real_samples(si, vr, 0, n_steps + 1) if ty == "Real" else
                 ts.time_series_integer_samples(si, vr, 0, n_steps + 1)
                 for c, si, vr, ty in plan if ty in ("Real", "Integer")}
    return out, first, retrieved


def run_ecos(sspf, h, n_steps, columns, tmp_path, rename=True):
    """ecos: {"time", column: [...]} after init and after each step (see the module docs on parameter sets)."""
    from ecospy.EcosSimulation import EcosSimulation
    from ecospy.lib import EcosLib

    EcosLib.set_log_level("err")
    types = _types(sspf)
    if rename:
        sspf = xcheck.rename_parameter_sets(sspf, pathlib.Path(tmp_path) / "ecos.ssp", "xcheck_initial")
    sim = EcosSimulation(ssp_path=str(sspf), step_size=h)
    try:
        assert sim.init(parameter_set="xcheck_initial" if rename else None), "ecos init failed"
        get = {"Real": sim.get_real, "Integer": sim.get_integer, "Boolean": sim.get_bool}
        plan = [(c, c.replace(".", "::", 1), get[types[c][0]]) for c in columns]
        out = {"time": []}
        for c in columns:
            out[c] = []

        def sample():
            out["time"].append(sim.get_time())
            for c, ident, g in plan:
                out[c].append(float(g(ident)))

        sample()
        for _ in range(n_steps):
            sim.step()
            sample()
        sim.terminate()
        return out
    finally:
        sim.free()


def _ring(tmp_path, n=6):
    w = xcheck.ring_of_passthroughs(n, algorithm="jacobi", stop_time=5.0)
    w.write(tmp_path)
    return w.ssp_path(tmp_path)


def _four(sspf, tmp_path, stop, columns, with_ecos=True):
    """pymaster is the reference; libcosim and ecos are compared with it first (so that a failure of the Rust
    master does not hide whether the other three agree), then the Rust master."""
    h = 0.1
    n = round(stop / h)
    ref = pymaster.simulate(sspf, stop_time=stop, step_size=h, algorithm="jacobi")
    assert len(ref["time"]) == n + 1
    # libcosim: its step k sample is after k steps; its row 0 is the state after initialization (tested below).
    lc = run_libcosim(sspf, h, n, columns)
    lc = {"time": [0.0] + lc["time"], **{c: [ref[c][0]] + lc[c] for c in columns}}
    xcheck.assert_bit_identical(ref, lc, columns, "pymaster", "libcosim")
    if with_ecos:
        ec = run_ecos(sspf, h, n, columns, tmp_path)
        xcheck.assert_bit_identical(ref, ec, columns, "pymaster", "ecos")
    ours = xcheck.master_simulate(sspf, tmp_path / "master.csv", "--algorithm", "jacobi", "--stop-time", repr(stop),
                                  "--step-size", repr(h), "-q")
    assert len(ours["time"]) == n + 1
    xcheck.assert_bit_identical(ref, ours, columns, "pymaster", "master")
    return ref


def test_ring_four_masters_bit_identical(tmp_path):
    """Six Passthroughs in a ring (Real, Integer and Boolean connections), 5 s: four masters, same bits."""
    sspf = _ring(tmp_path)
    cols = _outputs(sspf)
    ref = _four(sspf, tmp_path, 5.0, cols)
    assert len(set(ref["p1.y"])) > 10 and len(set(ref["p1.flag_out"])) == 2


def test_libcosim_first_row_is_state_after_initialization(tmp_path):
    """libcosim's step-0 time-series sample equals the other masters' first row (after exitInitialization),
    i.e. there is no offset at the start, so the last-value rows 1..n align with rows 1..n of the others."""
    sspf = _ring(tmp_path)
    cols = [c for c in _outputs(sspf) if c.endswith(".y") or c.endswith(".steps")]
    ref = pymaster.simulate(sspf, stop_time=1.0, step_size=0.1, algorithm="jacobi")
    _, first, _ = run_libcosim(sspf, 0.1, 10, cols, series=True)
    for c in cols:
        times, steps, vals = first[c]
        assert steps == [0] and times == [0], (c, first[c])
        assert xcheck.bits(vals[0]) == xcheck.bits(ref[c][0]), (c, vals[0], ref[c][0])


def test_libcosim_time_series_offset(tmp_path):
    """The documented quirk: asking libcosimpy's time-series observer for n+1 samples from step 0 after n steps
    returns n (steps 0..n-1: the last one is lost, nothing is shifted); the values equal the last-value rows."""
    sspf = _ring(tmp_path)
    cols = ["p1.y", "p4.y", "p2.steps"]
    n = 20
    out, _, retrieved = run_libcosim(sspf, 0.1, n, cols, series=True)
    for c in cols:
        times, steps, vals = retrieved[c]
        assert steps == list(range(n)), (c, steps)
        assert times == [k * 10 ** 8 for k in range(n)], (c, times)
        # Rows 1..n-1 of the last-value observer are steps 1..n-1.
        assert [xcheck.bits(v) for v in vals[1:]] == [xcheck.bits(v) for v in out[c][:n - 1]], c


def test_ecos_parameter_sets(tmp_path):
    """ecos applies only the parameter set named in init(): with the per-component names of make_systems.py and
    no name, no binding is applied (every Passthrough keeps gain 1, offset 0: y stays 0); with the renamed copy
    the results equal the other masters'."""
    sspf = _ring(tmp_path)
    cols = ["p1.y", "p2.y"]
    plain = run_ecos(sspf, 0.1, 10, cols, tmp_path, rename=False)
    assert all(y == 0.0 for c in cols for y in plain[c]), plain
    renamed = run_ecos(sspf, 0.1, 10, cols, tmp_path, rename=True)
    ref = pymaster.simulate(sspf, stop_time=1.0, step_size=0.1, algorithm="jacobi")
    xcheck.assert_bit_identical(ref, renamed, cols, "pymaster", "ecos")


def test_ecos_time_is_accumulated(tmp_path):
    """ecos's time after k steps of 0.1 is the accumulated sum (0.30000000000000004 after 3), as the Rust
    master and pymaster pass it to doStep; libcosim's is k * 10**8 ns exactly. The masters' time columns may
    therefore differ in the last digits (the comparisons allow that), never the values."""
    sspf = _ring(tmp_path)
    ec = run_ecos(sspf, 0.1, 3, ["p1.y"], tmp_path)
    assert ec["time"][3] == 0.1 + 0.1 + 0.1 != 0.3


def test_wheeled_framework_jacobi_four_masters(tmp_path):
    """The paper's wheeled framework system in Jacobi mode (each component sees the others' outputs of the
    previous communication point), 600 s: plant outputs and every other output, four masters, same bits."""
    sspf = xcheck.ssp("wheeled_framework")
    cols = _outputs(sspf)
    assert any(c.startswith("plant.") for c in cols)
    ref = _four(sspf, tmp_path, 600.0, cols)
    assert len(set(ref["plant.x"])) > 100
