"""fmpy's calls mean the same in `gos_fmi.simulate`: each keyword of `fmpy.simulate_fmu` that applies to a
Co-Simulation run is passed to both, on the same FMUs, and the arrays are compared bit for bit (names, dtypes,
values); keywords for what the master does not do are a TypeError naming them; `System` takes what `simulate`
takes, with the same meaning. Run in the venv that has only the wheel (tests/python/test_wheel.py's)."""

import json

from test_wheel import json_py, venv  # noqa: F401  (the fixture)

# The keyword sets, each given alike to fmpy.simulate_fmu and gos_fmi.simulate.
CASES = {
    "defaults": {},
    "output_interval is the communication step": {"stop_time": 2.0, "output_interval": 0.2},
    "stop time and start values by text": {"stop_time": 1.5, "start_values": {"x[1]": "0.3"}},
    "relative_tolerance": {"stop_time": 1.0, "relative_tolerance": 1e-4},
    "fmi_type": {"stop_time": 1.0, "fmi_type": "CoSimulation"},
    "record_events, apply_default_start_values, validate": {"stop_time": 1.0, "record_events": False,
                                                             "apply_default_start_values": True,
                                                             "validate": False},
    "debug_logging and a timeout that does not end it": {"stop_time": 1.0, "debug_logging": True,
                                                          "timeout": 600},
    "output": {"stop_time": 1.0, "output": ["y[1]"]},
}
FMUS = ["Homeokinesis1", "Postprocessing4", "WheeledRobot"]

# Indented as the tests' code, which run_py dedents as a whole.
SAME = """
        import numpy as np
        def same(a, b):
            return (a.dtype == b.dtype and len(a) == len(b)
                    and all(np.array_equal(a[n], b[n]) for n in a.dtype.names))
"""


def test_each_keyword_gives_fmpys_array(venv, tmp_path):
    r = json_py(venv, SAME + """
        import json, sys, fmpy, gos_fmi
        cases = json.loads(sys.argv[1])
        out = {}
        for name in json.loads(sys.argv[2]):
            f = gos_fmi.fmu(name)
            for case, kw in cases.items():
                if name != "Homeokinesis1" and ("start_values" in kw or "output" in kw):
                    continue  # names of the controller's variables
                theirs = fmpy.simulate_fmu(f, **kw)
                ours = gos_fmi.simulate(f, **kw)
                out[f"{name}: {case}"] = [same(ours, theirs), len(ours), len(theirs)]
        print(json.dumps(out))
    """, json.dumps(CASES), json.dumps(FMUS), cwd=tmp_path)
    assert r and all(v[0] for v in r.values()), {k: v for k, v in r.items() if not v[0]}
    # The DefaultExperiment's 600 s at 0.1 s: fmpy doubles the step until at most 1000 steps.
    assert r["WheeledRobot: defaults"][1] == 751, r


def test_step_finished_sees_fmpys_rows_and_stops_the_run_where_fmpys_does(venv, tmp_path):
    r = json_py(venv, SAME + """
        import json, fmpy, gos_fmi
        f = gos_fmi.fmu("Homeokinesis1")
        seen = {"ours": [], "theirs": []}
        def until(who):
            def step_finished(time, recorder):
                seen[who].append([time, len(recorder.rows)])
                return time < 1.0 - 1e-9
            return step_finished
        theirs = fmpy.simulate_fmu(f, stop_time=3.0, output_interval=0.1, step_finished=until("theirs"))
        ours = gos_fmi.simulate(f, stop_time=3.0, output_interval=0.1, step_finished=until("ours"))
        last = {}
        def keep(time, recorder):
            last["rows"] = recorder.result()
            return True
        full = gos_fmi.simulate(f, stop_time=0.5, output_interval=0.1, step_finished=keep)
        def boom(time, recorder):
            raise KeyError("from the callback")
        try:
            gos_fmi.simulate(f, stop_time=1.0, step_finished=boom)
            raised = None
        except KeyError as e:
            raised = str(e)
        print(json.dumps({"same": same(ours, theirs), "end": float(ours["time"][-1]), "seen": seen,
                          "result": same(last["rows"], full), "raised": raised}))
    """, cwd=tmp_path)
    assert r["same"] and abs(r["end"] - 1.0) < 1e-12, r
    assert r["seen"]["ours"] == r["seen"]["theirs"], r["seen"]
    assert r["result"], "recorder.result() after the last step is not the run's array"
    assert r["raised"] == "'from the callback'", r


def test_logger_gets_what_fmpys_logger_gets(venv, tmp_path):
    r = json_py(venv, """
        import json, pathlib, sys, fmpy, gos_fmi
        fmu = sys.argv[1]
        starts = {"fault_call": "doStep", "fault_status": "warning", "fault_time": 0.5}
        got = {"ours": [], "theirs": []}
        for who, sim in (("theirs", fmpy.simulate_fmu), ("ours", gos_fmi.simulate)):
            sim(fmu, stop_time=1.0, output_interval=0.1, start_values=starts,
                logger=lambda *a, who=who: got[who].append([x.decode() if isinstance(x, bytes) else x for x in a]))
        print(json.dumps(got))
    """, str(_passthrough()), cwd=tmp_path)
    assert r["theirs"], r
    assert r["ours"] == r["theirs"], r


def test_fmpys_other_keywords_and_model_exchange_of_a_cs_fmu_are_refused_by_name(venv, tmp_path):
    r = json_py(venv, """
        import json, gos_fmi
        f = gos_fmi.fmu("Homeokinesis1")
        out = {}
        for kw in ("visible", "fmi_call_logger", "model_description", "fmu_instance",
                   "set_input_derivatives", "remote_platform", "early_return_allowed", "use_event_mode",
                   "initialize", "terminate", "fmu_state", "set_stop_time", "no_such_keyword"):
            for where, call in (("simulate", gos_fmi.simulate), ("System", gos_fmi.System)):
                try:
                    call(f, **{kw: None})
                    out[f"{where} {kw}"] = "accepted"
                except TypeError as e:
                    out[f"{where} {kw}"] = "TypeError" if kw in str(e) else str(e)
        try:
            gos_fmi.simulate(f, fmi_type="ModelExchange")
        except gos_fmi.MasterError as e:
            out["ModelExchange"] = str(e)
        try:
            gos_fmi.simulate(f, solver="RK45")
        except ValueError as e:
            out["solver"] = str(e)
        try:
            gos_fmi.simulate(f, False, 0.0, 1.0, "CVode")   # fmpy's fifth positional is its solver
        except TypeError as e:
            out["positional"] = "TypeError"
        out["fmpy's four positions"] = len(gos_fmi.simulate(f, False, 0.0, 1.0))
        print(json.dumps(out))
    """, cwd=tmp_path)
    assert "not a Model Exchange FMU (no <ModelExchange> element)" in r.pop("ModelExchange")
    assert r.pop("solver") == "solver must be 'CVode' or 'Euler', not 'RK45'"
    assert r.pop("positional") == "TypeError"
    assert r.pop("fmpy's four positions") == 11
    assert set(r.values()) == {"TypeError"}, r


def test_system_takes_what_simulate_takes_with_the_same_meaning(venv, tmp_path):
    """Start values by text, output_interval as the step, an input array, isolation and an unpack limit:
    stepping a System to the stop time ends where simulate's run ends, value for value."""
    r = json_py(venv, SAME + """
        import json, sys, numpy as np, gos_fmi
        fmu = sys.argv[1]
        signal = np.array([(0.0, 0.0), (0.5, 4.5), (1.0, -2.0)], dtype=[("time", "f8"), ("u", "f8")])
        kw = dict(stop_time=1.0, output_interval=0.1, start_values={"gain": "2.5"}, input=signal,
                  isolate="all", unpack_limit="64M")
        ran = gos_fmi.simulate(fmu, **kw)
        out = {}
        with gos_fmi.System(fmu, **kw) as s:
            ys = [s.get("y")]
            while s.time < 1.0 - 1e-9:
                s.step()
                ys.append(s.get("y"))
            out["step"] = s.step_size
        out["y"] = ys == ran["y"].tolist()
        for where, call in (("simulate", gos_fmi.simulate), ("System", gos_fmi.System)):
            try:
                call(fmu, unpack_limit=100)
                out[where] = "no error"
            except gos_fmi.MasterError as e:
                out[where] = str(e)
        print(json.dumps(out))
    """, str(_passthrough()), cwd=tmp_path)
    assert r["step"] == 0.1 and r["y"], r
    for where in ("simulate", "System"):
        assert "100" in r[where] and "Passthrough.fmu" in r[where], r[where]


def _passthrough():
    from conftest import TEST_FMU_DIR

    return TEST_FMU_DIR / "Passthrough.fmu"


def test_every_fmpy_keyword_is_taken_or_refused_and_the_package_ships_its_types(venv, tmp_path):
    """Each parameter of fmpy.simulate_fmu is one of gos_fmi.simulate's or one of those refused by name;
    py.typed and the extension module's .pyi are installed, so editors and help() see the signatures."""
    r = json_py(venv, """
        import inspect, json, pathlib, fmpy, gos_fmi
        from gos_fmi import _run
        d = pathlib.Path(gos_fmi.__file__).parent
        ours = inspect.signature(gos_fmi.simulate).parameters
        theirs = inspect.signature(fmpy.simulate_fmu).parameters
        print(json.dumps({"files": [(d / n).is_file() for n in ("py.typed", "_native.pyi")],
                          "neither": [n for n in theirs if n not in ours and n not in _run._FMPY_NOT_HERE],
                          "both": [n for n in theirs if n in ours and n in _run._FMPY_NOT_HERE]}))
    """, cwd=tmp_path)
    assert r == {"files": [True, True], "neither": [], "both": []}, r
