"""FMI 3.0 Model Exchange: `master simulate` on the FMI 3.0 ME faces of the C test models (tests/test_fmu_me_c/
fmume3.c, built by `cargo xtask fmus` into target/fmu3-me-test; each checks every call against the FMI 3.0 ME
state machine, section 3.2) against fmpy.simulate_fmu(fmi_type="ModelExchange") with its FMI 3.0 loop
(simulation.py simulateME), the independent referee.

- Euler: fmpy's ForwardEuler in the same call order as for FMI 2.0 (get x, get dx, x + dt dx, set x, get z,
  fmi3SetTime), so the rows are fmpy's bit for bit, with record_events too; and the master's FMI 3.0 rows are its
  FMI 2.0 rows of the same model (one integrator behind both faces).
- VanDerPol3 provides fmi3GetDirectionalDerivative: the BDF's Jacobian, as VanDerPol's FMI 2.0 one.
- Variable step: the master's BDF at rtol 1e-6 within the tolerance of fmpy's CVode at rtol 1e-10, and the bounce
  times of the ball within 1e-6 of the exact ones.
"""

import math
import shutil

import numpy as np
import pytest
from fmpy.validation import validate_fmu

import xcheck
from conftest import TARGET
from test_model_exchange import SAMPLED_LAG, impacts
from test_wheel import json_py, venv  # noqa: F401  (the fixture)

ME3_DIR = TARGET / "fmu3-me-test"
ME_DIR = TARGET / "fmu-me-test"
IDS = ["Decay", "BouncingBall", "Sampled", "VanDerPol"]
# Robertson is stiff: explicit Euler at the step of the others diverges, so it runs with the BDF only.
BDF_IDS = IDS + ["Robertson"]
ALL = BDF_IDS + ["TerminateME", "NoConverge", "Lag"]


def me3_fmu(name):
    return xcheck.need(ME3_DIR / f"{name}3.fmu", f"the FMI 3.0 Model Exchange test FMU {name}3")


ours = xcheck.master_me


def theirs(name, events=False, **kw):
    return xcheck.fmpy_me(me3_fmu(name), events, **kw)


@pytest.mark.parametrize("name", ALL)
def test_fmpy_validation_and_master_validate_report_nothing(name):
    assert validate_fmu(str(me3_fmu(name))) == []
    p = xcheck.run_master(["validate", me3_fmu(name)])
    assert "no problems found" in p.stdout + p.stderr, p.stdout + p.stderr


def test_master_info_names_the_model_exchange_interface():
    p = xcheck.run_master(["info", me3_fmu("BouncingBall")])
    assert "FMI version:      3.0" in p.stdout, p.stdout
    assert "Model Exchange (modelIdentifier BouncingBall3, 2 states, 1 event indicators)" in p.stdout, p.stdout


@pytest.mark.parametrize("events", [False, True])
@pytest.mark.parametrize("name", IDS)
def test_euler_rows_are_fmpys_bit_for_bit(tmp_path, name, events):
    ref = theirs(name, events, solver="Euler", step_size=0.01, output_interval=0.01)
    got = ours(tmp_path, me3_fmu(name), "--solver", "euler", "--step-size", "0.01", events=events)
    columns = [c for c in ref.dtype.names if c != "time"]
    assert len(got["time"]) == len(ref)
    xcheck.assert_bit_identical(got, {c: list(ref[c]) for c in ref.dtype.names}, columns, "master", "fmpy")


@pytest.mark.parametrize("name,solver", [(n, s) for n in IDS for s in ("euler", "cvode")] + [("Robertson", "cvode")])
def test_fmi3_face_gives_the_fmi2_faces_rows(tmp_path, name, solver):
    """The same model code behind both faces and one integrator: the same file, byte for byte."""
    (tmp_path / "2").mkdir()
    (tmp_path / "3").mkdir()
    args = ["--solver", solver, "--step-size", "0.01"]
    v2 = ours(tmp_path / "2", xcheck.need(ME_DIR / f"{name}.fmu", name), *args, events=True)
    v3 = ours(tmp_path / "3", me3_fmu(name), *args, events=True)
    assert (tmp_path / "2" / f"{name}.csv").read_bytes() == (tmp_path / "3" / f"{name}3.csv").read_bytes()
    assert len(v2["time"]) == len(v3["time"]) > 100


@pytest.mark.parametrize("name", BDF_IDS)
def test_bdf_is_within_the_tolerance_of_a_tight_reference_as_fmpys_cvode(tmp_path, name):
    ref = theirs(name, solver="CVode", relative_tolerance=1e-10, output_interval=0.01)
    cv = theirs(name, solver="CVode", relative_tolerance=1e-6, output_interval=0.01)
    got = ours(tmp_path, me3_fmu(name), "--solver", "cvode", "--relative-tolerance", "1e-6", "--step-size", "0.01")
    assert len(got["time"]) == len(ref) == len(cv)
    worst = {"master": 0.0, "fmpy CVode": 0.0}
    for c in ref.dtype.names[1:]:
        scale = max(1.0, float(np.max(np.abs(ref[c]))))
        worst["master"] = max(worst["master"], float(np.max(np.abs(np.array(got[c]) - ref[c]))) / scale)
        worst["fmpy CVode"] = max(worst["fmpy CVode"], float(np.max(np.abs(cv[c] - ref[c]))) / scale)
    assert worst["master"] < 1e-3 and worst["master"] < 20 * max(worst["fmpy CVode"], 1e-6), worst


def test_bouncing_ball_impact_times_match_the_exact_ones_within_1e_6(tmp_path):
    """State events located by the BDF's root finding on fmi3GetEventIndicators (FMI 3.0 section 3.1)."""
    g, e = 9.81, 0.7
    got = ours(tmp_path, me3_fmu("BouncingBall"), "--solver", "cvode", "--relative-tolerance", "1e-8",
               "--step-size", "0.01")
    t1 = math.sqrt(2 / g)
    exact = [t1]
    for k in range(1, 4):
        exact.append(exact[-1] + 2 * e ** k * t1)
    t, v = got["time"], got["v"]
    rows = impacts(t, v)
    assert len(rows) >= 4, rows
    for k, i in enumerate(rows[:4]):
        t_k = t[i] + v[i] / g - e ** (k + 1) * t1
        assert abs(t_k - exact[k]) < 1e-6, (k, t_k, exact[k])


def test_sampled_time_events_are_exact(tmp_path):
    """Time events from fmi3UpdateDiscreteStates' nextEventTime (FMI 3.0 section 3.1): x(n T) = x0 (1 - k T)^n,
    x linear in between, so Euler hits it to rounding."""
    got = ours(tmp_path, me3_fmu("Sampled"), "--solver", "euler", "--step-size", "0.01")
    for t, x in zip(got["time"], got["x"]):
        n = math.floor(t / 0.1 + 1e-9)
        exact = 0.9 ** n * (1 - (t - 0.1 * n))
        assert abs(x - exact) < 1e-12, (t, x, exact)


def test_ssp_components_of_fmi3_model_exchange_fmus_run_as_their_fmi2_faces(tmp_path):
    """SSP 1.0 implementation="ModelExchange" with Sampled feeding Lag: the FMI 3.0 Sampled3 with the FMI 2.0 Lag,
    and both FMI 3.0 (Sampled3, Lag3: an FMI 3.0 ME input set between communication points), write the file the
    all-FMI-2.0 system writes."""
    for n in ("Sampled", "Lag"):
        shutil.copy(xcheck.need(ME_DIR / f"{n}.fmu", n), tmp_path / f"{n}.fmu")
        shutil.copy(me3_fmu(n), tmp_path / f"{n}3.fmu")
    (tmp_path / "sys2.ssd").write_text(SAMPLED_LAG)
    mixed = SAMPLED_LAG.replace('source="Sampled.fmu"', 'source="Sampled3.fmu"')
    (tmp_path / "sys3.ssd").write_text(mixed)
    (tmp_path / "sys33.ssd").write_text(mixed.replace('source="Lag.fmu"', 'source="Lag3.fmu"'))
    outs = []
    for v in ("2", "3", "33"):
        out = tmp_path / f"out{v}.csv"
        xcheck.master_simulate(tmp_path / f"sys{v}.ssd", out, "--solver", "cvode", "--step-size", "0.01",
                               "--record", "s.x,lag.u,lag.x", "-q")
        outs.append(out.read_bytes())
    assert outs[0] == outs[1] == outs[2]
    assert len(outs[0].splitlines()) == 102


def test_nan_derivative_names_the_fmi3_call(tmp_path):
    out = tmp_path / "nan.csv"
    p = xcheck.run_master(["simulate", me3_fmu("Decay"), "--start-value", "nan_at=0.5", "--solver", "euler",
                           "--output", out], check=False)
    assert p.returncode == 1
    assert "error: Decay: solver Euler: der(x) = NaN at t = 0.51 (fmi3GetContinuousStateDerivatives)" \
        in p.stderr, p.stderr


def test_co_simulation_of_a_model_exchange_only_fmu_is_one_error_line(tmp_path):
    p = xcheck.run_master(["simulate", me3_fmu("Decay"), "--interface-type", "CoSimulation", "-o",
                           tmp_path / "o.csv"], check=False)
    lines = [line for line in p.stderr.splitlines() if line.startswith("error:")]
    assert p.returncode == 1 and len(lines) == 1, p.stderr
    assert "Decay3.fmu" in lines[0] and "no <CoSimulation> element" in lines[0], lines[0]


def test_python_simulate_is_fmpys_fmi3_model_exchange_run(venv, tmp_path):
    """gos_fmi.simulate on an FMI 3.0 ME-only FMU: with fmi_type="ModelExchange" and Euler fmpy's array byte for
    byte, record_events False and (without fmi_type, its default) True; with CVode within 1e-4 of fmpy's; System
    stepped to the end holds simulate's last row."""
    r = json_py(venv, """
        import json, sys, numpy as np, fmpy, gos_fmi
        f = sys.argv[1]
        kw = dict(stop_time=1.0, step_size=0.01, record_events=False)
        ours = gos_fmi.simulate(f, fmi_type="ModelExchange", solver="Euler", **kw)
        theirs = fmpy.simulate_fmu(f, fmi_type="ModelExchange", solver="Euler", **kw)
        ev = gos_fmi.simulate(f, solver="Euler", stop_time=1.0, step_size=0.01)
        ev_ref = fmpy.simulate_fmu(f, fmi_type="ModelExchange", solver="Euler", stop_time=1.0, step_size=0.01)
        cv = gos_fmi.simulate(f, solver="CVode", relative_tolerance=1e-6, **kw)
        ref = fmpy.simulate_fmu(f, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-6, **kw)
        with gos_fmi.System(f, fmi_type="ModelExchange", solver="Euler", stop_time=1.0, step_size=0.01) as s:
            s.initialize()
            while s.time < 1.0 - 1e-9:
                s.step()
            end = [float(x) for x in s.get_values(["h", "v"])]
        print(json.dumps({"system": end == [float(ours["h"][-1]), float(ours["v"][-1])],"names": [ours.dtype.names, theirs.dtype.names],
                          "same": bool(ours.tobytes() == theirs.tobytes()),
                          "events": [len(ev), bool(ev.tobytes() == ev_ref.tobytes())],
                          "rows": [len(ours), len(theirs), len(cv)],
                          "cvode": float(max(np.max(np.abs(cv[c] - ref[c])) for c in ("h", "v")))}))
    """, str(me3_fmu("BouncingBall")), cwd=tmp_path)
    assert r["names"][0] == r["names"][1] == ["time", "h", "v"], r
    assert r["same"] and r["rows"] == [101, 101, 101], r
    assert r["events"] == [103, True], r
    assert r["cvode"] < 1e-4, r
    assert r["system"], r


def test_a_non_converging_event_iteration_is_one_error_line_naming_fmi3_update_discrete_states(tmp_path):
    p = xcheck.run_master(["simulate", me3_fmu("NoConverge"), "--output", tmp_path / "nc.csv"], check=False)
    lines = [line for line in p.stderr.splitlines() if line.startswith("error:")]
    assert p.returncode == 1 and len(lines) == 1, p.stderr
    assert "NoConverge" in lines[0] and "t = 0.3" in lines[0] and "fmi3UpdateDiscreteStates" in lines[0], lines[0]
