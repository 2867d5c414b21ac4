"""The same .ssp in Jacobi mode in four masters: the Rust master (`--algorithm jacobi`), pymaster.py (fmpy),
libcosimpy 0.0.6 (libcosim) and ecospy 0.7.2 (ecos). On every shipped system they agree at every macro step
on every variable, bit for bit except where the time grids differ by an ulp (see TIME_GRID_ULPS).

What each tool really does (read from their Python sources in site-packages and from libcosim's and ecos's C++
sources, and checked by the tests below):

- libcosimpy: `CosimExecution.from_ssp_file(ssp, step_size)` takes the step in integer nanoseconds (0.1 s =
  10**8 ns) and parses the SSD itself, including the inline ParameterBindings (Real, Integer, Boolean, String).
  Its fixed-step algorithm is Jacobi: all slaves step (in parallel threads) from the values at t, then the
  connections are transferred. It ignores our org.gos.execution annotation, so it cannot run Gauss-Seidel. The
  execution initializes on the first step call (libcosim's fixed_step_algorithm::initialize and
  slave_simulator): setupExperiment and enterInitializationMode for every slave, then one round per slave of
  "set the inputs transferred so far, read the outputs" for every slave,
  each round followed by the transfer of every connection; then set the inputs, exitInitializationMode, read
  the outputs and transfer once more (set at the first doStep). So the inputs are handed over in
  Initialization Mode as many times as there are slaves, as the Rust master and pymaster do
  (`test_initialization_rounds`). Time points are integer nanoseconds.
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
  shows the difference. `init()` does as many rounds as there are instances of "set the transferred inputs,
  read the outputs" for every instance, each followed by the transfer of every connection, in Initialization
  Mode; the first round sets nothing (nothing was transferred yet), so the inputs are set one time fewer than
  in libcosim before exitInitializationMode; then it reads, transfers and sets them in Step Mode. Where the
  start values need every round (an algebraic loop at initialization, such as the ring of Passthroughs) ecos's
  differ from the others' (`test_initialization_rounds`); the shipped systems have none
  (`test_shipped_system_every_variable_equals_libcosim_and_ecos`).
  After each step ecos transfers and sets the inputs at once, so an input read after the step to t_k holds the
  value for the next step (the others set it at the start of the next step). Time is accumulated as t + h in
  doubles (0.30000000000000004 after 3 steps of 0.1). Needs libtbb.so.12: the pinned `tbb` wheel puts it in the
  venv, and the test command puts the venv's lib/ on LD_LIBRARY_PATH.
"""

import json
import math
import pathlib
import signal
import subprocess
import sys

import pytest
from fmpy import read_model_description

import pymaster
import xcheck

NS = 1_000_000_000
ECOS_CHILD = pathlib.Path(__file__).with_name("ecos_child.py")
# A clean exit, or the two ends of oneTBB's race at exit (test_ecospy_exit_race.py).
ECOS_EXIT_STATUSES = (0, -signal.SIGSEGV, -signal.SIGABRT)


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
    """ecos: {"time", column: [...]} after init and after each step (see the module docs on parameter sets), run in
    a child process (ecos_child.py). The child may die of SIGSEGV or SIGABRT at exit after printing its complete
    result: that is oneTBB's race at exit (test_ecospy_exit_race.py), accepted here and only then."""
    types = _types(sspf)
    if rename:
        sspf = xcheck.rename_parameter_sets(sspf, pathlib.Path(tmp_path) / "ecos.ssp", "xcheck_initial")
    spec = {"ssp": str(sspf), "h": h, "n": n_steps, "parameter_set": "xcheck_initial" if rename else None,
            "plan": [(c, c.replace(".", "::", 1), types[c][0]) for c in columns]}
    p = subprocess.run([sys.executable, str(ECOS_CHILD)], input=json.dumps(spec), capture_output=True, text=True,
                       timeout=600)
    results = [line for line in p.stdout.splitlines() if line.startswith("RESULT ")]
    assert len(results) == 1 and p.returncode in ECOS_EXIT_STATUSES, \
        f"ecos child: exit status {p.returncode}\nstdout:\n{p.stdout[-4000:]}\nstderr:\n{p.stderr[-4000:]}"
    return json.loads(results[0][len("RESULT "):])


def _ring_start(n, rounds):
    """The y of xcheck.ring_of_passthroughs(n) after `rounds` Jacobi hand-overs in Initialization Mode (y = gain*u
    + offset from u = 0), computed as the FMU computes it."""
    gains = [0.9 + 0.01 * i for i in range(1, n + 1)]
    offsets = [0.25 * (-1) ** i for i in range(1, n + 1)]
    y = [g * 0.0 + c for g, c in zip(gains, offsets)]
    for _ in range(rounds):
        u = [y[(i - 1) % n] for i in range(n)]
        y = [g * x + c for g, x, c in zip(gains, u, offsets)]
    return y


def _ring(tmp_path, n=6):
    w = xcheck.ring_of_passthroughs(n, algorithm="jacobi", stop_time=5.0)
    w.write(tmp_path)
    return w.ssp_path(tmp_path)


def _four(sspf, tmp_path, stop, columns, ecos_columns=None):
    """pymaster is the reference; libcosim and ecos (on ecos_columns, default all) are compared with it first (so
    that a failure of the Rust master does not hide whether the other three agree), then the Rust master."""
    h = 0.1
    n = round(stop / h)
    ref = pymaster.simulate(sspf, stop_time=stop, step_size=h, algorithm="jacobi")
    assert len(ref["time"]) == n + 1
    # libcosim: its step k sample is after k steps; its row 0 is the state after initialization (tested below).
    lc = run_libcosim(sspf, h, n, columns)
    lc = {"time": [0.0] + lc["time"], **{c: [ref[c][0]] + lc[c] for c in columns}}
    xcheck.assert_bit_identical(ref, lc, columns, "pymaster", "libcosim")
    ecos_columns = columns if ecos_columns is None else ecos_columns
    if ecos_columns:
        ec = run_ecos(sspf, h, n, ecos_columns, tmp_path)
        xcheck.assert_bit_identical(ref, ec, ecos_columns, "pymaster", "ecos")
    ours = xcheck.master_simulate(sspf, tmp_path / "master.csv", "--algorithm", "jacobi", "--stop-time", repr(stop),
                                  "--step-size", repr(h), "-q")
    assert len(ours["time"]) == n + 1
    xcheck.assert_bit_identical(ref, ours, columns, "pymaster", "master")
    return ref


def test_ring_four_masters_bit_identical(tmp_path):
    """Six Passthroughs in a ring (Real, Integer and Boolean connections), 5 s: four masters, same bits. The ring
    is an algebraic loop in Initialization Mode (y = gain*u + offset), so its start values depend on the number
    of hand-overs there (test_initialization_rounds): ecos does one fewer than the others and its Real columns
    differ; its Integer and Boolean ones (computed in steps only) are compared."""
    sspf = _ring(tmp_path)
    cols = _outputs(sspf)
    types = _types(sspf)
    ref = _four(sspf, tmp_path, 5.0, cols, ecos_columns=[c for c in cols if types[c][0] != "Real"])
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
    # The bound gains and offsets are in force: the start values of five rounds (test_initialization_rounds).
    want = _ring_start(6, 5)
    assert [xcheck.bits(renamed[c][0]) for c in cols] == [xcheck.bits(x) for x in want[:2]]


def test_ecos_time_is_accumulated(tmp_path):
    """ecos's time after k steps of 0.1 is the accumulated sum (0.30000000000000004 after 3), as pymaster passes
    it to doStep; the Rust master's is t0 + k*h, libcosim's k * 10**8 ns exactly. The masters' time columns may
    therefore differ in the last digits (the comparisons allow that); values only where an FMU reads the time
    (TIME_GRID_ULPS)."""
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


def _numeric_variables(sspf):
    """Every Real, Integer and Boolean variable of every component (Strings cannot be compared as numbers)."""
    return [c for c, (ty, _, _) in _types(sspf).items() if ty != "String"]


# Where a referee's values are equal to ours within 1e-12 relative instead of bit for bit, and why: the
# framework's Post in schedule mode computes its ramp from the communication point and step size, and the
# masters' time grids differ by ulps (ours t_n = t0 + n*h with h_n = t_(n+1) - t_n, ecos's accumulated t + h
# with h fixed, libcosim's k * 10**8 ns). The first differences are in Post's outputs only (checked), the rest
# follows from them; every other system is bit-identical.
TIME_GRID_ULPS = {"hand_framework": {"ecos", "libcosim"}}
TIME_READERS = ("post.",)


def _assert_equal(system, referee, ours, theirs, cols, rel=1e-12):
    """Bit for bit, or (for the pairs in TIME_GRID_ULPS) within `rel` with at least one column not bit for bit."""
    n = len(ours["time"])
    assert len(theirs["time"]) == n, (referee, len(theirs["time"]), n)
    for i in range(n):
        assert math.isclose(ours["time"][i], theirs["time"][i], rel_tol=1e-12, abs_tol=1e-9), (referee, i)
    inexact = []
    for c in cols:
        for i, (x, y) in enumerate(zip(ours[c], theirs[c])):
            if xcheck.bits(x) == xcheck.bits(y):
                continue
            assert math.isclose(x, y, rel_tol=rel, abs_tol=0.0), \
                f"{system}: {c} at row {i} (t = {ours['time'][i]!r}): {x!r} (master) vs {y!r} ({referee})"
            inexact.append((i, c))
            break
    if referee in TIME_GRID_ULPS.get(system, ()):
        assert inexact, f"{system}: {referee} is bit-identical now: remove it from TIME_GRID_ULPS"
        first = min(i for i, _ in inexact)
        assert all(c.startswith(TIME_READERS) for i, c in inexact if i == first), sorted(inexact)[:8]
    else:
        assert not inexact, f"{system}: {len(inexact)} columns differ from {referee} by ulps: {sorted(inexact)[:8]}"


SHIPPED_SSPS = ["hand_direct", "hand_framework", "wheeled_direct", "wheeled_framework", "wheeled_primitives"]


def test_every_shipped_ssp_is_listed():
    assert sorted(p.stem for p in xcheck.SSP_DIR.glob("*.ssp")) == sorted(SHIPPED_SSPS)


@pytest.mark.parametrize("name", SHIPPED_SSPS)
def test_shipped_system_every_variable_equals_libcosim_and_ecos(name, tmp_path):
    """The referees: each shipped .ssp in Jacobi mode, 30 s at h = 0.1, every Real, Integer and Boolean variable
    of every component (parameters, inputs, outputs, locals) at every step, bit for bit in libcosim, ecos and the
    Rust master. That includes the initialization (FMI 2.0 section 4.4: inputs set in Initialization Mode; row 0
    is the state after it): libcosim's row 0 is its time-series sample of step 0 (Real and Integer; its
    observers hold no Boolean before the first step). Times: ecos and the master accumulate t + h, libcosim
    counts nanoseconds (k * 10**8 ns), so the time columns agree within 1e-12 relative, not bit for bit; the
    FMUs see the same communication points up to that ulp and the values are bit-identical. Inputs: see below."""
    sspf = xcheck.ssp(name)
    cols = _numeric_variables(sspf)
    types = _types(sspf)
    h, stop = 0.1, 30.0
    n = round(stop / h)
    ours = xcheck.master_simulate(sspf, tmp_path / "master.csv", "--algorithm", "jacobi", "--stop-time", repr(stop),
                                  "--step-size", repr(h), "--record", "all", "-q")
    assert len(ours["time"]) == n + 1
    assert set(cols) <= set(ours), sorted(set(cols) - set(ours))[:10]

    ec = run_ecos(sspf, h, n, cols, tmp_path)
    # ecos hands the outputs of t_k over right after the step to t_k and samples after that; libcosim and the
    # master hand them over at the start of the next step (the same communication point, before the next doStep),
    # so an input read at t_k (k >= 1) is, in ecos, the value ours shows at t_(k+1).
    inputs = [c for c in cols if types[c][2] == "input"]
    assert inputs
    for c in inputs:
        ec[c] = [ec[c][0]] + ec[c][:-1]
    _assert_equal(name, "ecos", ours, ec, cols)

    lc, first, _ = run_libcosim(sspf, h, n, cols, series=True)
    row0 = {}
    for c in cols:
        if types[c][0] == "Boolean":
            row0[c] = ours[c][0]
        else:
            _, steps, vals = first[c]
            assert steps == [0], (c, first[c])
            row0[c] = float(vals[0])
    lc = {"time": [0.0] + lc["time"], **{c: [row0[c]] + lc[c] for c in cols}}
    _assert_equal(name, "libcosim", ours, lc, cols)
    # Not a trivial run: the plant moved.
    moving = [c for c in cols if c.startswith("plant.") and len(set(ours[c])) > 100]
    assert moving, "no plant variable changed"


def test_initialization_rounds(tmp_path):
    """libcosim and ecos hand the connections over in Initialization Mode, one round per instance, and so do the
    Rust master and pymaster: in a ring of six Passthroughs (y = gain*u + offset, computed in Initialization
    Mode) the values at the start time are those after exactly six Jacobi rounds (not five, not seven) in all
    four masters."""
    n = 6
    sspf = _ring(tmp_path, n)
    want = _ring_start(n, n)
    assert want != _ring_start(n, n - 1) and want != _ring_start(n, n + 1)
    cols = [f"p{i}.y" for i in range(1, n + 1)]
    _, first, _ = run_libcosim(sspf, 0.1, 1, cols, series=True)
    ec = run_ecos(sspf, 0.1, 1, cols, tmp_path)
    ours = xcheck.master_simulate(sspf, tmp_path / "master.csv", "--stop-time", "0.1", "-q")
    ref = pymaster.simulate(sspf, stop_time=0.1, step_size=0.1, algorithm="jacobi")
    for k, c in enumerate(cols):
        got = {"libcosim": first[c][2][0], "master": ours[c][0], "pymaster": ref[c][0]}
        for who, x in got.items():
            assert xcheck.bits(x) == xcheck.bits(want[k]), (who, c, x, want[k])
        # ecos: its first round sets no input (nothing was transferred yet), and the hand-over after the exit is
        # in Step Mode, where outputs change only in doStep: n - 1 effective rounds.
        assert xcheck.bits(ec[c][0]) == xcheck.bits(_ring_start(n, n - 1)[k]), (c, ec[c][0])
        # After the first step, ecos's values are one round behind ours.
        assert xcheck.bits(ec[c][1]) == xcheck.bits(want[k]), (c, ec[c][1])
