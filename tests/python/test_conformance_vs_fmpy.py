"""Where FMI 2.0 leaves the master a choice that changes the numbers, our master does what fmpy does: the
tolerance of `fmi2SetupExperiment` (4.2.1) and the end of a run by Discard + Terminated (4.2.3)."""

from __future__ import annotations

from fmpy import simulate_fmu

import xcheck


def test_tolerance_as_in_fmpy(tmp_path):
    """`Decay` integrates with substeps of sqrt(tolerance): fmpy passes the DefaultExperiment tolerance (1e-6),
    so must we, for the same bits."""
    fmu = xcheck.test_fmu("Decay")
    ours = xcheck.master_simulate(fmu, tmp_path / "d.csv", "--record", "x,tolerance", "-q")
    theirs = simulate_fmu(str(fmu), output=["x", "tolerance"])
    assert list(theirs["tolerance"]) == [1e-6] * len(theirs)
    xcheck.assert_bit_identical(ours, {n: list(theirs[n]) for n in theirs.dtype.names}, ["x", "tolerance"],
                                "master", "fmpy")


def test_terminated_as_in_fmpy(tmp_path):
    """Passthrough ends the run at t = 0.5 (Discard, fmi2Terminated true): both tools stop there with exit status
    0, and record the same rows, including the second row at fmi2LastSuccessfulTime."""
    fmu = xcheck.test_fmu("Passthrough")
    starts = {"fault_call": "doStep", "fault_status": "terminate", "fault_time": 0.5, "u": 2.0}
    args = [a for k, v in starts.items() for a in ("--start-value", f"{k}={v}")]
    p = xcheck.run_master(["simulate", fmu, "--stop-time", "1", "--record", "y,steps", "-o", tmp_path / "t.csv",
                           *args])
    assert "Passthrough ended the simulation at t = 0.5" in p.stderr, p.stderr
    ours = xcheck.read_csv(tmp_path / "t.csv")
    theirs = simulate_fmu(str(fmu), stop_time=1.0, start_values=starts, output=["y", "steps"])
    assert ours["time"] == [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.5]
    assert len(theirs) == len(ours["time"]) and list(theirs["time"][-2:]) == [0.5, 0.5]
    xcheck.assert_bit_identical(ours, {n: list(theirs[n]) for n in theirs.dtype.names}, ["y", "steps"],
                                "master", "fmpy")
