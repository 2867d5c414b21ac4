"""Every shipped FMU alone: `master simulate` and `fmpy.simulate_fmu(fmi_type='CoSimulation')` with the same stop
time and step give exactly equal floats at every recorded time for every output.

Both masters do the same calls for a single FMU: setupExperiment(t0, stop), enterInitializationMode, the start
values, exitInitializationMode, then getOutputs / doStep(t, h) / getOutputs. Every Real input gets a distinct,
in-range constant start value in both (`--start-value` / `start_values=`), so that the FMUs do something
non-trivial (with all inputs at 0 a controller's output would stay 0 and the comparison would prove little).

Known convention difference, tested explicitly: fmpy computes communication points as t0 + n*h and passes
step sizes (t0 + (n+1)*h) - (t0 + n*h), which are not exactly h for h = 0.1; the Rust master passes exactly h
and accumulates t + h. An FMU whose outputs depend on h at the last bit (an integrator) could differ for that
reason alone, so each FMU is also compared at the dyadic step 1/8 s, where both conventions give the same
times and steps exactly; at its default step, `test_default_step` states which FMUs are sensitive.
"""

import math
import re

import pytest
from fmpy import read_model_description, simulate_fmu

import xcheck
from conftest import shipped_fmus

FMUS = shipped_fmus()
IDS = [p.stem for p in FMUS]
PLANTS = {"WheeledRobot", "Hand"}
DYADIC = 0.125
# Start values that make an FMU do more than pass its constant inputs through: Post in Q-learning mode with a
# short passive phase decides (randomly, seeded) every 0.2 s; the hand's Post (Q-learning needs 4 channels) ramps
# p, q open on its schedule while trigger (object present) is false.
EXTRA = {
    "Postprocessing4": {"mode": "qlearning", "t_passive_end": 1.0},
    "Postprocessing15": {"mode": "schedule", "trigger": False},
}


def _stop(md, h):
    """A short run: plants a few seconds of simulated time, the rest 10 s; a whole number of steps."""
    stop = 3.0 if md.modelName in PLANTS else 10.0
    return round(stop / h) * h


def _input_values(md):
    """A distinct constant for every Real input, inside its range: 0.3, -0.25, 0.35, -0.3, ... (normalized
    sensor/motor signals are in [-1, 1])."""
    vals = {}
    k = 0
    for v in md.modelVariables:
        if v.causality == "input" and v.type == "Real":
            x = (0.3 + 0.05 * (k // 2)) * (-1) ** k
            if v.start is not None and float(v.start) > 0:
                x = abs(x)  # e.g. Pre's p[i] (the gain Post applied) must stay > 0
            x = max(x, float(v.min)) if v.min is not None else x
            x = min(x, float(v.max)) if v.max is not None else x
            vals[v.name] = x
            k += 1
    return vals


def _compare(fmu, tmp_path, h):
    md = read_model_description(str(fmu))
    stop = _stop(md, h)
    inputs = _input_values(md)
    names = {v.name for v in md.modelVariables}
    inputs.update(EXTRA.get(md.modelName, {}))
    if "physics_step" in names and h == DYADIC:
        # The plants step whole multiples of their physics step (0.01 s by default, never a divisor of 1/8 in
        # binary); 1/64 s is, so the dyadic run stays exact all the way down.
        inputs["physics_step"] = DYADIC / 8
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert outputs, f"{fmu.stem} has no outputs"
    ref = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop, step_size=h, output_interval=h,
                       start_values=inputs, output=outputs)
    args = ["--stop-time", repr(stop), "--step-size", repr(h), "--record", "outputs", "-q"]
    for name, x in inputs.items():
        text = x if isinstance(x, str) else str(x).lower() if isinstance(x, bool) else repr(x)
        args += ["--start-value", f"{name}={text}"]
    ours = xcheck.master_simulate(fmu, tmp_path / "master.csv", *args)
    assert list(ours)[0] == "time", f"the first CSV column is {list(ours)[0]!r}, not time"
    n_steps = round(stop / h)
    assert len(ours["time"]) == n_steps + 1, f"{len(ours['time'])} rows for {n_steps} steps"
    assert len(ref) == n_steps + 1, f"fmpy returned {len(ref)} rows for {n_steps} steps"
    fm = {"time": [float(t) for t in ref["time"]]}
    for name in outputs:
        fm[name] = [float(x) for x in ref[name]]
    assert set(outputs) <= set(ours), f"master CSV lacks outputs {sorted(set(outputs) - set(ours))}"
    xcheck.assert_bit_identical(ours, fm, outputs, "master", "fmpy")
    # The comparison must not be vacuous: some output moves.
    moving = [n for n in outputs if len({xcheck.bits(x) for x in fm[n]}) > 1]
    assert moving, f"no output of {fmu.stem} changes over {stop} s: the comparison proves nothing"
    return ours, fm, outputs


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_dyadic_step_bit_identical(fmu, tmp_path):
    """h = 1/8 s: times and steps are exact in binary, so both masters feed every FMU identical arguments
    (plants: physics_step = 1/64 s)."""
    _compare(fmu, tmp_path, DYADIC)


@pytest.mark.parametrize("fmu", FMUS, ids=IDS)
def test_default_step(fmu, tmp_path):
    """The FMU's default step (0.1 s for ours): bit-identical too, unless the FMU uses h at the last bit; then
    the first difference must be tiny and appear only where fmpy's step differs from h."""
    md = read_model_description(str(fmu))
    h = float(md.defaultExperiment.stepSize)
    try:
        _compare(fmu, tmp_path, h)
    except AssertionError as e:
        if "differ; first" not in str(e):
            raise
        # Which steps does fmpy make that are not exactly h? If none, a difference is a real bug.
        stop = _stop(md, h)
        n = round(stop / h)
        jitter = [k for k in range(n) if (k + 1) * h - k * h != h]
        assert jitter, f"fmpy's steps are all exactly h, yet the results differ: {e}"
        row = int(re.search(r"at row (\d+)", str(e)).group(1))
        assert row > jitter[0], f"the results differ at row {row}, before fmpy's first inexact step {jitter[0]}: {e}"
        pytest.fail(f"{fmu.stem} at h = {h}: results differ ({e}); fmpy passes {len(jitter)} of {n} steps that "
                    f"are not exactly h (first at step {jitter[0]}): the FMU's output depends on h at the last "
                    "bit; the dyadic-step test is the exact comparison")


def test_inputs_reach_the_fmus(tmp_path):
    """The start values of the inputs are applied by the master (else both could agree on the trivial run):
    Homeokinesis1 with x[1] = 0.3 moves, with x[1] = 0 its output stays 0."""
    fmu = xcheck.fmu("Homeokinesis1")
    zero = xcheck.master_simulate(fmu, tmp_path / "zero.csv", "--stop-time", "5", "--step-size", "0.1", "-q",
                                  "--start-value", "x[1]=0")
    moved = xcheck.master_simulate(fmu, tmp_path / "moved.csv", "--stop-time", "5", "--step-size", "0.1", "-q",
                                   "--start-value", "x[1]=0.3")
    assert all(y == 0.0 for y in zero["y[1]"]), zero["y[1]"][:10]
    assert any(abs(y) > 1e-3 for y in moved["y[1]"]), moved["y[1]"][:10]
    assert all(math.isfinite(y) and abs(y) <= 1.0 for y in moved["y[1]"])
