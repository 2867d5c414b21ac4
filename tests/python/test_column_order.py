"""The CSV of `master simulate` on one FMU has the columns in fmpy's order, the order of `fmpy.simulate_fmu`'s
fields (fmpy/simulation.py `Recorder`: grouped by type, Float32, Float64, Int8, UInt8, Int16, UInt16, Int32,
UInt32, Int64, UInt64, Boolean for FMI 3.0, an Enumeration with Int64; Real, Integer, Boolean for FMI 2.0; each
group in model-description order), an array split into its elements in row-major order (FMI 3.0 section
2.4.7.1). `gos_fmi.simulate` has the same order (test_wheel.py)."""

from __future__ import annotations

import csv

import pytest
from fmpy import read_model_description, simulate_fmu

import xcheck


def _header(path):
    with open(path, newline="") as f:
        return next(csv.reader(f))


@pytest.mark.parametrize("fmu", [
    pytest.param(lambda: xcheck.test_fmu3("AllTypes3"), id="AllTypes3"),
    # FMI 2.0 descriptions whose outputs interleave Real, Integer and Boolean.
    pytest.param(lambda: xcheck.fmu("WheeledRobot"), id="WheeledRobot"),
    pytest.param(lambda: xcheck.fmu("Postprocessing4"), id="Postprocessing4"),
])
def test_the_csv_has_fmpys_column_order(fmu, tmp_path):
    path = fmu()
    xcheck.run_master(["simulate", path, "--stop-time", "0.2", "-o", tmp_path / "a.csv", "-q"])
    ref = simulate_fmu(str(path), stop_time=0.2)
    ours = _header(tmp_path / "a.csv")
    assert ours == list(xcheck.flat_columns(ref)) and ours[0] == "time", (ours, ref.dtype.names)
    # Not vacuous: the model description lists these outputs in another order.
    described = [v.name for v in read_model_description(str(path)).modelVariables if v.causality == "output"]
    ours_bases = list(dict.fromkeys(n.split("[")[0] for n in ours[1:]))
    assert ours_bases != [n for n in described if n in ours_bases], ours_bases
