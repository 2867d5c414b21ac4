"""tests/bench/bench_masters.py still runs: every master of the benchmark completes a few macro steps on the
six-Passthrough ring and reports a time (the timings themselves are not asserted: a benchmark, not a
timed test)."""

import pathlib
import re
import subprocess
import sys

BENCH = pathlib.Path(__file__).resolve().parents[1] / "bench" / "bench_masters.py"


def test_bench_masters_smoke():
    p = subprocess.run([sys.executable, str(BENCH), "--steps", "200", "--python-steps", "40", "--cli-steps", "400",
                        "--wheeled-seconds", "0.5"], capture_output=True,
                       text=True, timeout=600)
    assert p.returncode == 0, f"{p.stdout}\n{p.stderr}"
    for name in ("C floor", "master simulate", "libcosimpy", "ecospy", "fmpy"):
        line = next((l for l in p.stdout.splitlines() if l.startswith(name)), None)
        assert line, f"no result line for {name}:\n{p.stdout}"
        us = float(re.split(r"\s{2,}", line.strip())[1])
        assert us == us and us >= 0, line  # a number; with few steps setup noise may round it to 0
