"""`master simulate --interface-type ModelExchange` against fmpy.simulate_fmu(fmi_type="ModelExchange"), the
independent referee, on the C test FMUs of tests/test_fmu_me_c (built by `cargo xtask fmus` into
target/fmu-me-test; each checks every call against the FMI 2.0 ME state machine, section 3.2.3).

- Euler: fmpy's ForwardEuler steps from output point to output point (cut at time events) in the order
  get x, get dx, x + dt dx, set x, get z, fmi2SetTime; ours does the same, so the rows are the same bit for bit,
  with record_events too (the rows just before and after each event; fmpy's default, and the master's).
- Variable step: fmpy's CVode and our BDF (diffsol) at rtol 1e-6 are each within the tolerance of a reference at
  rtol 1e-10 (fmpy's CVode), and so are the bounce times of the ball.
"""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

import xcheck
from test_wheel import json_py, venv  # noqa: F401  (the fixture)
from conftest import TARGET

ME_DIR = TARGET / "fmu-me-test"
IDS = ["Decay", "BouncingBall", "Sampled", "Robertson", "VanDerPol", "TerminateME", "NoConverge", "Lag"]


def me_fmu(name):
    return xcheck.need(ME_DIR / f"{name}.fmu", f"the Model Exchange test FMU {name}")


def ours(tmp_path, name, *extra, events=False):
    return xcheck.master_me(tmp_path, me_fmu(name), *extra, events=events)


def theirs(name, events=False, **kw):
    return xcheck.fmpy_me(me_fmu(name), events, **kw)


@pytest.mark.parametrize("name", IDS)
def test_fmpy_validation_reports_nothing(name):
    assert validate_fmu(str(me_fmu(name))) == []


@pytest.mark.parametrize("events", [False, True])
@pytest.mark.parametrize("name", ["Decay", "BouncingBall", "Sampled", "VanDerPol", "TerminateME"])
def test_euler_rows_are_fmpys_bit_for_bit(tmp_path, name, events):
    """With events (record_events): also the rows just before and after each event. The ball has two more
    events than bounces, as in fmpy: Euler compares the indicators after an event with those before it
    (fmpy's ForwardEuler.reset does nothing), so the bounce that sets h < 0 to 0 is followed by a state event
    at the next step."""
    ref = theirs(name, events, solver="Euler", step_size=0.01, output_interval=0.01)
    got = ours(tmp_path, name, "--solver", "euler", "--step-size", "0.01", events=events)
    columns = [c for c in ref.dtype.names if c != "time"]
    if name == "TerminateME" and not events:
        # fmpy ends the loop at the terminating event before it records that point; ours keeps the row at the
        # time the FMU ended the run (as for Co-Simulation FMUs that terminate), one row more. With events,
        # the row just before that event is the last, in both.
        assert len(got["time"]) == len(ref) + 1 and got["time"][-1] == 0.5
    else:
        assert len(got["time"]) == len(ref)
    if events and name in ("BouncingBall", "Sampled"):
        # One more row at each event (the ball's 4 bounces and the 4 events after them, Sampled's 10 samples).
        extra = {"BouncingBall": 8, "Sampled": 10}[name]
        assert len(ref) == len(theirs(name, solver="Euler", step_size=0.01, output_interval=0.01)) + extra
    xcheck.assert_bit_identical(got, {c: list(ref[c]) for c in ref.dtype.names}, columns, "master", "fmpy")


def reference(name, **kw):
    return theirs(name, solver="CVode", relative_tolerance=1e-10, output_interval=0.01, **kw)


@pytest.mark.parametrize("name,mu", [("Decay", None), ("BouncingBall", None), ("Sampled", None), ("Robertson", None),
                                     ("VanDerPol", 1.0), ("VanDerPol", 1000.0)])
def test_bdf_is_within_the_tolerance_of_a_tight_reference_as_fmpys_cvode(tmp_path, name, mu):
    """VanDerPol provides directional derivatives (the BDF's Jacobian); the others get forward differences."""
    starts = {} if mu is None else {"mu": mu}
    extra = [] if mu is None else ["--start-value", f"mu={mu!r}"]
    ref = reference(name, start_values=starts)
    cv = theirs(name, solver="CVode", relative_tolerance=1e-6, output_interval=0.01, start_values=starts)
    got = ours(tmp_path, name, "--solver", "cvode", "--relative-tolerance", "1e-6", "--step-size", "0.01", *extra)
    assert len(got["time"]) == len(ref) == len(cv)
    worst = {"master": 0.0, "fmpy CVode": 0.0}
    for c in ref.dtype.names[1:]:
        scale = max(1.0, float(np.max(np.abs(ref[c]))))
        worst["master"] = max(worst["master"], float(np.max(np.abs(np.array(got[c]) - ref[c]))) / scale)
        worst["fmpy CVode"] = max(worst["fmpy CVode"], float(np.max(np.abs(cv[c] - ref[c]))) / scale)
    # A global error of a few hundred times the local tolerance (the bouncing ball's error grows at each
    # impact); fmpy's CVode at the same tolerance is the yardstick.
    assert worst["master"] < 1e-3 and worst["master"] < 20 * max(worst["fmpy CVode"], 1e-6), worst


def impacts(t, v):
    """The first row after each bounce (where v jumps up)."""
    return [i for i in range(1, len(t)) if v[i] > v[i - 1] + 1e-3]


def test_bouncing_ball_impact_times_match_the_reference_within_1e_6(tmp_path):
    g, e = 9.81, 0.7
    got = ours(tmp_path, "BouncingBall", "--solver", "cvode", "--relative-tolerance", "1e-8", "--step-size",
               "0.01")
    # The exact impacts: t1 = sqrt(2 h0 / g), then flights of 2 e^k v1 / g.
    t1 = math.sqrt(2 / g)
    exact = [t1]
    for k in range(1, 4):
        exact.append(exact[-1] + 2 * e ** k * g * t1 / g)
    t, v = got["time"], got["v"]
    rows = impacts(t, v)
    assert len(rows) >= 4, rows
    # After impact k (speed up: e^k v1) v is linear: v(t) = e^k g t1 - g (t - t_k), so t_k = t + v/g - e^k t1.
    for k, i in enumerate(rows[:4]):
        t_k = t[i] + v[i] / g - e ** (k + 1) * t1
        assert abs(t_k - exact[k]) < 1e-6, (k, t_k, exact[k])


@pytest.mark.parametrize("events", ["false", "true"])
def test_non_converging_event_iteration_is_one_error_line_with_the_rows_before(tmp_path, events):
    out = tmp_path / "nc.csv"
    p = xcheck.run_master(["simulate", me_fmu("NoConverge"), "--output", out, "--record-events", events],
                          check=False)
    assert p.returncode == 1
    lines = [line for line in p.stderr.splitlines() if line.startswith("error:")]
    assert len(lines) == 1 and "NoConverge" in lines[0] and "t = 0.3" in lines[0] \
        and "fmi2NewDiscreteStates" in lines[0], p.stderr
    rows = xcheck.read_csv(out)
    # With event rows, the row just before the event that failed is the last.
    assert abs(rows["time"][-1] - (0.3 if events == "true" else 0.29)) < 1e-12


def test_step_size_below_the_minimum_is_one_error_line_with_the_rows_before(tmp_path):
    """x' = x^2, x(0) = 1 (Decay with k = 0, q = 1) blows up at t = 1: the BDF cannot proceed there."""
    out = tmp_path / "blow.csv"
    p = xcheck.run_master(["simulate", me_fmu("Decay"), "--start-value", "k=0", "--start-value", "q=1",
                           "--relative-tolerance", "1e-8", "--output", out], check=False)
    assert p.returncode == 1
    lines = [line for line in p.stderr.splitlines() if line.startswith("error:")]
    assert len(lines) == 1, p.stderr
    assert lines[0].startswith("error: Decay: solver BDF (diffsol): the step size fell below the minimum") \
        and "at t = 0.99" in lines[0], lines[0]
    rows = xcheck.read_csv(out)
    assert len(rows["time"]) == 100 and abs(rows["time"][-1] - 0.99) < 1e-12
    assert all(abs(x - 1 / (1 - t)) < 1e-4 / (1 - t) for t, x in zip(rows["time"], rows["x"]))


@pytest.mark.parametrize("solver", ["euler", "cvode"])
def test_isolated_model_exchange_run_writes_the_same_file_and_errors(tmp_path, solver):
    """--isolate all: the ME instance and its integrator run in the child; the CSV (event rows included) and
    the error lines are the in-process ones."""
    for name, extra in [("BouncingBall", []), ("Sampled", []), ("NoConverge", []),
                        ("Decay", ["--start-value", "k=0", "--start-value", "q=1"])]:
        runs = []
        for iso in ([], ["--isolate", "all"]):
            out = tmp_path / f"{name}{len(iso)}.csv"
            p = xcheck.run_master(["simulate", me_fmu(name), "--solver", solver, "--output", out, *extra, *iso],
                                  check=False)
            runs.append((p.returncode, [line for line in p.stderr.splitlines() if line.startswith("error:")],
                         out.read_bytes()))
        assert runs[0] == runs[1], name
        assert runs[0][0] == (0 if name in ("BouncingBall", "Sampled") else 1), (name, runs[0][:2])


def test_nan_derivative_is_one_error_line_naming_it(tmp_path):
    out = tmp_path / "nan.csv"
    p = xcheck.run_master(["simulate", me_fmu("Decay"), "--start-value", "nan_at=0.5", "--solver", "euler",
                           "--output", out], check=False)
    assert p.returncode == 1
    assert "error: Decay: solver Euler: der(x) = NaN at t = 0.51 (fmi2GetDerivatives)" in p.stderr, p.stderr
    # The row at 0.51 came from the derivative at 0.5 (finite); the one at 0.51 is NaN.
    assert xcheck.read_csv(out)["time"][-1] == 0.51


def test_python_simulate_is_fmpys_model_exchange_run(venv, tmp_path):
    """gos_fmi.simulate(fmi_type="ModelExchange", solver="Euler") returns fmpy.simulate_fmu's array, field for
    field and bit for bit, with record_events False and with its default True; with CVode both are within 1e-4
    of each other (rtol 1e-6); an ME-only FMU runs as Model Exchange without fmi_type."""
    r = json_py(venv, """
        import json, sys, numpy as np, fmpy, gos_fmi
        f = sys.argv[1]
        kw = dict(stop_time=1.0, step_size=0.01, record_events=False)
        ours = gos_fmi.simulate(f, fmi_type="ModelExchange", solver="Euler", **kw)
        theirs = fmpy.simulate_fmu(f, fmi_type="ModelExchange", solver="Euler", **kw)
        cv = gos_fmi.simulate(f, solver="CVode", relative_tolerance=1e-6, **kw)
        ref = fmpy.simulate_fmu(f, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-6, **kw)
        kw.pop("record_events")
        ev = gos_fmi.simulate(f, fmi_type="ModelExchange", solver="Euler", **kw)
        ev_ref = fmpy.simulate_fmu(f, fmi_type="ModelExchange", solver="Euler", **kw)
        print(json.dumps({"names": [ours.dtype.names, theirs.dtype.names],
                          "same": bool(ours.tobytes() == theirs.tobytes()),
                          "events": [len(ev), bool(ev.tobytes() == ev_ref.tobytes())],
                          "rows": [len(ours), len(theirs), len(cv)],
                          "cvode": float(max(np.max(np.abs(cv[c] - ref[c])) for c in ("h", "v")))}))
    """, str(me_fmu("BouncingBall")), cwd=tmp_path)
    assert r["names"][0] == r["names"][1] == ["time", "h", "v"], r
    assert r["same"] and r["rows"] == [101, 101, 101], r
    assert r["events"] == [103, True], r
    assert r["cvode"] < 1e-4, r


def test_python_defaults_of_a_model_exchange_only_fmu_are_fmpys(venv, tmp_path):
    """Without fmi_type an FMU with only <ModelExchange> runs as Model Exchange with fmpy's defaults (output
    interval from the run's length), and its Euler rows are fmpy's."""
    r = json_py(venv, """
        import json, sys, fmpy, gos_fmi
        f = sys.argv[1]
        ours = gos_fmi.simulate(f, solver="Euler")
        theirs = fmpy.simulate_fmu(f, fmi_type="ModelExchange", solver="Euler")
        print(json.dumps({"rows": [len(ours), len(theirs)], "same": bool(ours.tobytes() == theirs.tobytes())}))
    """, str(me_fmu("Decay")), cwd=tmp_path)
    assert r == {"rows": [1001, 1001], "same": True}, r


SAMPLED_LAG = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="sampled_lag">
  <ssd:System name="sys">
    <ssd:Elements>
      <ssd:Component name="s" source="Sampled.fmu" implementation="ModelExchange">
        <ssd:Connectors><ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="lag" source="Lag.fmu" implementation="ModelExchange">
        <ssd:Connectors><ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="s" startConnector="x" endElement="lag" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"""


@pytest.mark.parametrize("solver", ["euler", "cvode"])
def test_ssp_model_exchange_component_is_fmpys_integration_over_each_interval(tmp_path, solver):
    """SSP 1.0 section 5.3.2, implementation="ModelExchange": the Lag component (x' = (u - x) / tau), fed by the
    Sampled one, is what fmpy computes when it integrates Lag alone over each communication interval from the
    state the master had, with the input the master gave it for that interval (the row after it records it).
    Euler: equal to the last ulp (fmpy's own end time start + (stop - start) can round one ulp away from the
    master's grid time, which moves dt by an ulp); CVode against the master's BDF: within the tolerance."""
    import shutil
    for n in ("Sampled", "Lag"):
        shutil.copy(me_fmu(n), tmp_path / f"{n}.fmu")
    (tmp_path / "sys.ssd").write_text(SAMPLED_LAG)
    got = xcheck.master_simulate(tmp_path / "sys.ssd", tmp_path / "out.csv", "--solver", solver, "--step-size",
                                 "0.01", "--relative-tolerance", "1e-8", "--record", "lag.u,lag.x", "-q")
    t, u, x = got["time"], got["lag.u"], got["lag.x"]
    assert len(t) == 101
    exact = 0
    for k in range(len(t) - 1):
        r = simulate_fmu(str(tmp_path / "Lag.fmu"), fmi_type="ModelExchange", solver=solver.replace("cvode", "CVode")
                         .replace("euler", "Euler"), start_time=t[k], stop_time=t[k + 1], step_size=t[k + 1] - t[k],
                         output_interval=t[k + 1] - t[k], relative_tolerance=1e-8,
                         start_values={"x": x[k], "u": u[k + 1]}, record_events=False)
        ref = float(r["x"][-1])
        if solver == "euler":
            assert abs(ref - x[k + 1]) <= 2 * math.ulp(x[k + 1]), (k, ref, x[k + 1])
            exact += ref == x[k + 1]
        else:
            assert abs(ref - x[k + 1]) < 1e-6, (k, ref, x[k + 1])
    if solver == "euler":
        assert exact >= 80, exact
