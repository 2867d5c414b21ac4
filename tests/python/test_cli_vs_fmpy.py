"""`master simulate --input` and `--output-interval` against fmpy.simulate_fmu (fmpy's own choices: inputs
applied at the start of every step, Real inputs interpolated linearly, Integer inputs held; the output interval
is its communication step). fmpy also shortens a step to land on a time where a discrete input changes; ours
keeps the step size, so the signal here changes on the step grid only."""

import numpy as np
from fmpy import simulate_fmu

import xcheck


def test_input_file_matches_fmpy(tmp_path):
    fmu = xcheck.test_fmu("Passthrough")
    signal = np.array([(0.0, 0.0, 1), (0.5, 4.5, 3), (1.0, -2.0, 2), (1.0, 7.0, 4), (2.0, 1.0, 4)],
                      dtype=[("time", np.float64), ("u", np.float64), ("k", np.int32)])
    ref = simulate_fmu(str(fmu), start_time=0.0, stop_time=2.0, step_size=0.1, input=signal,
                       output=["y", "k_out"])
    inp = tmp_path / "in.csv"
    inp.write_text("time,u,k\n" + "".join(f"{float(t)!r},{float(u)!r},{int(k)}\n" for t, u, k in signal))
    out = tmp_path / "r.csv"
    xcheck.run_master(["simulate", fmu, "--stop-time", "2", "--step-size", "0.1", "--input", inp,
                       "--record", "y,k_out", "--output", out, "-q"])
    ours = xcheck.read_csv(out)
    assert len(ours["time"]) == len(ref["time"])
    for name in ("time", "y", "k_out"):
        for a, b in zip(ours[name], ref[name]):
            assert abs(a - b) <= 1e-12 * max(1.0, abs(b)), (name, list(ours[name]), list(ref[name]))


def test_output_interval_records_fmpys_points_at_its_multiples(tmp_path):
    """fmpy takes its output interval as the communication step; ours steps at the step size and records the
    points on multiples of DT, so its rows are fmpy's rows (communication step 0.1) at 0, 0.5, 1, ..."""
    fmu = xcheck.test_fmu("Passthrough")
    ref = simulate_fmu(str(fmu), stop_time=2.0, output_interval=0.1, output=["steps"])
    out = tmp_path / "r.csv"
    xcheck.run_master(["simulate", fmu, "--stop-time", "2", "--step-size", "0.1", "--output-interval", "0.5",
                       "--record", "steps", "--output", out, "-q"])
    ours = xcheck.read_csv(out)
    assert list(ours["time"]) == [0.0, 0.5, 1.0, 1.5, 2.0]
    picked = [float(s) for t, s in zip(ref["time"], ref["steps"]) if abs(t / 0.5 - round(t / 0.5)) < 1e-9]
    assert list(ours["steps"]) == picked == [0.0, 5.0, 10.0, 15.0, 20.0]
