#!/usr/bin/env python3
"""Benchmark: the Python package's in-process master against the `master` program, on the ring of six Passthrough
FMUs of bench_masters.py (Jacobi, h = 0.1 s), printing min / median / max over interleaved repeats.

  1. `master simulate ring.ssp --record none -q`, N steps, minus a run of N/100 steps (start-up cancels out);
  2. `gos_fmi.simulate(ring.ssp, output=[])` in the wheel's venv (only `time` recorded), the same subtraction;
  3. one `System.step()` call from Python against `System.step(n)` (one native call for n steps): the cost of a
     call from Python beyond the master's step.

Every repeat runs 1, 2 and 3 side by side, so a change of the machine's load hits all of them; ratios are taken
within a repeat. How to run (after `cargo xtask test` or `cargo xtask dist`, which make target/dist and the
venvs):

    target/venv/bin/python tests/bench/bench_python.py                  # 5 repeats of 5*10^6 steps
    target/venv/bin/python tests/bench/bench_python.py --steps 200000 --repeats 3
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import textwrap
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))
sys.path.insert(0, str(HERE))

from bench_masters import H, ring  # noqa: E402
from conftest import MASTER, TARGET  # noqa: E402

CHILD = """
import json, sys, time, gos_fmi
path, n, repeat_calls = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
h = 0.1
def sim(steps):
    t0 = time.perf_counter()
    r = gos_fmi.simulate(path, stop_time=steps * h, step_size=h, output=[])
    assert len(r) == steps + 1
    return time.perf_counter() - t0
long, short = sim(n), sim(n // 100)
with gos_fmi.System(path, stop_time=1e12, step_size=h) as s:
    s.initialize()
    step = s.step
    t0 = time.perf_counter()
    for _ in range(repeat_calls):
        step()
    loop = time.perf_counter() - t0
    t0 = time.perf_counter()
    step(repeat_calls)
    native = time.perf_counter() - t0
print(json.dumps({"sim_us": (long - short) / (n - n // 100) * 1e6,
                  "call_us": (loop - native) / repeat_calls * 1e6,
                  "native_step_us": native / repeat_calls * 1e6}))
"""


def cli_run(ssp, steps):
    t0 = time.perf_counter()
    subprocess.run([str(MASTER), "simulate", str(ssp), "--stop-time", repr(steps * H), "--step-size", repr(H),
                    "--record", "none", "-q"], check=True)
    return time.perf_counter() - t0


def row(label, xs):
    """One line in bench_masters.py's style: label, min, median, max."""
    return f"{label:<50} {min(xs):>10.3f} {statistics.median(xs):>10.3f} {max(xs):>10.3f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=5_000_000)
    ap.add_argument("--calls", type=int, default=1_000_000, help="System.step() calls per repeat")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--python", type=pathlib.Path, default=TARGET / "wheel-venv" / "bin" / "python",
                    help="a python with the wheel installed (tests/python/test_wheel.py makes target/wheel-venv)")
    a = ap.parse_args()
    if not a.python.exists():
        sys.exit(f"{a.python} is missing: run the wheel tests first (cargo xtask test) or pass --python")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}
    rows = {"cli": [], "py": [], "ratio": [], "call": [], "native": []}
    with tempfile.TemporaryDirectory() as tmp:
        ssp = ring(pathlib.Path(tmp))
        for _ in range(a.repeats):
            cli = (cli_run(ssp, a.steps) - cli_run(ssp, a.steps // 100)) / (a.steps - a.steps // 100) * 1e6
            p = subprocess.run([str(a.python), "-c", textwrap.dedent(CHILD), str(ssp), str(a.steps), str(a.calls)],
                               env=env, cwd=tmp, capture_output=True, text=True, check=True)
            r = json.loads(p.stdout.strip().splitlines()[-1])
            rows["cli"].append(cli)
            rows["py"].append(r["sim_us"])
            rows["ratio"].append(r["sim_us"] / cli)
            rows["call"].append(r["call_us"])
            rows["native"].append(r["native_step_us"])
    print(f"ring of six Passthrough FMUs, Jacobi, h = {H} s; {a.repeats} interleaved repeats; start-up removed")
    print(f"steps per run: {a.steps} (master simulate, gos_fmi.simulate), {a.calls} System.step() calls")
    print()
    print(f"{'µs per macro step':<50} {'min':>10} {'median':>10} {'max':>10}")
    print(row("master simulate --record none", rows["cli"]))
    print(row("gos_fmi.simulate(output=[])", rows["py"]))
    print(row("System.step(n), per step", rows["native"]))
    print(row("one System.step() call beyond it", rows["call"]))
    print()
    print(f"{'ratios of runs side by side (same repeat)':<50} {'min':>10} {'median':>10} {'max':>10}")
    print(row("gos_fmi.simulate / master simulate", rows["ratio"]))


if __name__ == "__main__":
    main()
