"""tests/bench/bench_masters.py still runs: with one repeat of a few macro steps every master of the benchmark
(the C floor, `master simulate` with and without recording, bench_ring when built, libcosimpy, ecospy, fmpy and
the wheeled pair) completes and every figure and ratio line is printed with finite numbers. The timings
themselves are not asserted (a benchmark, not a timed test); with so few steps the figures taken as a long run
minus a short one are noise and may even be negative, so only those timed in-process must be positive."""

import json
import math
import os
import pathlib
import re
import subprocess
import sys

from conftest import MASTER

BENCH = pathlib.Path(__file__).resolve().parents[1] / "bench" / "bench_masters.py"
ROW = re.compile(r"^(\S.*?)\s+(-?[\d.]+|nan|inf)\s+(-?[\d.]+|nan|inf)\s+(-?[\d.]+|nan|inf)$")

FIGURES = ["C floor", "master simulate --record none", "master simulate, default outputs",
           "master simulate --record all", "libcosimpy", "ecospy", "fmpy", "wheeled framework system",
           "WheeledRobot alone"]
RATIOS = ["master simulate / C floor", "libcosimpy / C floor", "ecospy / C floor", "fmpy loop / C floor",
          "default outputs / --record none", "--record all / --record none",
          "wheeled framework system / WheeledRobot alone"]
IN_PROCESS = ["C floor", "master bench_ring", "libcosimpy", "ecospy", "bench_ring (in-process) / C floor",
              "libcosimpy / C floor", "ecospy / C floor"]


def test_bench_masters_smoke(tmp_path):
    out = tmp_path / "samples.json"
    p = subprocess.run([sys.executable, str(BENCH), "--repeats", "2", "--steps", "50", "--wheeled-seconds", "1",
                        "--json", str(out)], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, f"{p.stdout}\n{p.stderr}"
    rows = {}
    for line in p.stdout.splitlines():
        m = ROW.match(line)
        if m:
            rows[m.group(1)] = [float(x) for x in m.groups()[1:]]
    figures, ratios = FIGURES[:], RATIOS[:]
    if pathlib.Path(os.environ.get("GOS_BENCH_RING") or MASTER.parent / "bench_ring").exists():
        figures.append("master bench_ring")
        ratios += ["bench_ring (in-process) / C floor", "master simulate / bench_ring"]
    for name in figures + ratios + ["default outputs (24 values)", "--record all (78 values)"]:
        label = next((l for l in rows if l.startswith(name)), None)
        assert label, f"no line for {name}:\n{p.stdout}"
    for label, (lo, med, hi) in rows.items():
        assert all(math.isfinite(x) for x in (lo, med, hi)), f"{label}: {lo} {med} {hi}\n{p.stdout}"
        assert lo <= med <= hi, label
        if any(label.startswith(n) for n in IN_PROCESS):
            assert lo > 0, f"{label}: {lo}"
    samples = json.loads(out.read_text())["samples"]
    assert all(len(samples[k]) == 2 for k in ("c", "cli", "rec_outputs", "rec_all", "libcosimpy", "ecospy",
                                               "fmpy", "wheeled_framework", "wheeled_alone")), samples
