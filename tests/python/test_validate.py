"""`master validate` against the referee fmpy: fmpy's validator checks the model description only, fmpy's
FMU2Slave runs the binary. Where fmpy's validator finds a problem, ours finds it too; where only running the
binary shows it (crane-fmu's MobileCraneStraight.fmu cannot be instantiated, in fmpy as in our master), ours
reports it as well."""

import pathlib
import subprocess
import sys
import zipfile

import pytest
from fmpy.validation import validate_fmu

import xcheck
from conftest import shipped_fmus
from test_third_party import SITE, libpython, python_env

CRANE_DIR = pathlib.Path(SITE) / "examples"


def master_validate(path, preload=None, env=None):
    args = ["validate", path] + (["--preload", preload] if preload else [])
    p = xcheck.run_master(args, check=False, env=env)
    assert p.returncode in (0, 1), p.stderr
    return p.returncode, [l for l in p.stdout.splitlines() if l.strip()]


@pytest.mark.parametrize("fmu", shipped_fmus(), ids=lambda p: p.stem)
def test_shipped_fmus_pass_both(fmu):
    assert validate_fmu(str(fmu)) == []
    code, lines = master_validate(fmu)
    assert code == 0 and lines == [], lines


@pytest.mark.parametrize("name", ["MobileCrane", "DrivingForce", "HarmonicOscillator6D", "MobileCraneStraight"])
def test_crane_fmus(name):
    fmu = CRANE_DIR / f"{name}.fmu"
    assert fmu.exists(), f"{fmu} missing: is crane-fmu installed?"
    assert validate_fmu(str(fmu)) == [], "fmpy's validator sees no model-description problem"
    code, lines = master_validate(fmu, preload=libpython(), env=python_env(site=True))
    if name == "MobileCraneStraight":
        # fmpy cannot instantiate it either, in a fresh interpreter: a problem that only running the binary
        # shows. (In an interpreter that already ran MobileCrane.fmu it does instantiate: its Python module
        # is then cached in sys.modules, so the FMU depends on what ran before it.)
        script = f"from fmpy import simulate_fmu; simulate_fmu({str(fmu)!r}, stop_time=0.1)"
        p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300,
                           env=python_env())
        assert p.returncode != 0 and "Failed to instantiate" in p.stderr, p.stderr[-2000:]
        assert code == 1 and len(lines) == 1 and "fmi2Instantiate with the model description's GUID failed" in lines[0]
    else:
        assert code == 0 and lines == [], lines


def test_a_problem_fmpy_finds_is_found_too(tmp_path):
    """A calculated parameter given a start value (FMI 2.0 2.2.7: start is forbidden with initial="calculated")."""
    src = xcheck.test_fmu("Passthrough")
    bad = tmp_path / "Passthrough.fmu"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(bad, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                i = text.index('name="gain2"')
                j = text.index("<Real/>", i)
                data = (text[:j] + '<Real start="2.0"/>' + text[j + len("<Real/>"):]).encode()
            zout.writestr(item, data)
    fmpy_problems = validate_fmu(str(bad))
    assert any("gain2" in p and "calculated" in p for p in fmpy_problems), fmpy_problems
    code, lines = master_validate(bad)
    assert code == 1 and any('"gain2"' in l and "calculated" in l for l in lines), lines
