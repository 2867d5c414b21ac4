#!/usr/bin/env python3
"""Benchmark: the same ring of six Passthrough FMUs (p_i.y -> p_(i+1).u, Jacobi, h = 0.1 s) in five masters, in
one go, printing microseconds per macro step and per FMU step and the ratio to the C floor.

  1. our master: `master simulate ring.ssp --record none -q` (wall time of a long run minus a short run, so
     loading, unzipping and initialization cancel out), and its in-process `bench_ring` if built;
  2. fmpy: the Python loop of tests/python/pymaster.py on FMU2Slave (set inputs / doStep / get outputs);
  3. libcosimpy: CosimExecution.from_ssp_file + step(n) (libcosim's fixed-step Jacobi, threaded);
  4. ecospy: EcosSimulation(ssp_path=..., step_size=...).step(n);
  5. the C floor: tests/bench/c_floor.c compiled at run time with cc, calling fmi2SetReal/fmi2DoStep/
     fmi2GetReal of the six instances directly, the least any master can do.

How to run (after `cargo xtask fmus`, which builds target/fmu-test/Passthrough.fmu and target/release/master):

    target/venv/bin/python tests/bench/bench_masters.py            # 20000 steps per tool (fmpy: 2000, CLI: 10^6)
    target/venv/bin/python tests/bench/bench_masters.py --steps 200000 --python-steps 5000
    GOS_TARGET_DIR=/other/target python tests/bench/bench_masters.py --steps 50    # a quick smoke run

It is not part of the test suite (timings are not assertions); tests/python/test_bench_smoke.py runs it with a
few steps to keep it working. Needs cc and the pinned Python tools (with target/venv/lib on LD_LIBRARY_PATH for
ecospy's oneTBB, as the test command sets it).

It also prints the figures of the command-line path: `master simulate` with `--record none` against the
in-process loop, the recording cost per value and step with the default outputs and with `--record all`, and the
wheeled framework system (7 FMUs) against the WheeledRobot alone (constant motor commands), both `--record none`.
"""

import argparse
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))

import pymaster  # noqa: E402
import xcheck  # noqa: E402

N_FMUS = 6
H = 0.1


def ring(folder):
    """The ring as .ssp (Real connections only: the C floor does exactly these calls)."""
    w = xcheck.SsdWriter("bench_ring", algorithm="jacobi", step_size=H, stop_time=1.0, set_name="bench")
    pt = xcheck.test_fmu("Passthrough")
    for i in range(1, N_FMUS + 1):
        w.component(f"p{i}", pt, gain=0.9 + 0.01 * i, offset=0.25 * (-1) ** i)
    for i in range(1, N_FMUS + 1):
        w.connect(f"p{i}", "y", f"p{i % N_FMUS + 1}", "u")
    w.write(folder)
    return w.ssp_path(folder)


def _timed_master(args):
    t = time.perf_counter()
    xcheck.run_master(["simulate", *args, "-q"])
    return time.perf_counter() - t


def bench_master(sspf, steps, tmp, record="none"):
    """µs per macro step of `master simulate` (wall time of a long run minus a short run, so loading, unzipping
    and initialization cancel out), and the number of recorded values per row."""
    out = tmp / f"m_{record}.csv"

    def run(n):
        args = [sspf, "--stop-time", repr(n * H), "--step-size", repr(H), "--algorithm", "jacobi", "--output", out]
        if record != "outputs":
            args += ["--record", record]
        return _timed_master(args)

    short = max(1, steps // 100)
    run(short)  # warm the page cache
    dt = min(run(steps) for _ in range(2)) - min(run(short) for _ in range(2))
    columns = 0
    if record != "none":
        with open(out) as f:
            columns = f.readline().count(",")
    return max(dt, 0.0) / (steps - short) * 1e6, columns


def bench_wheeled(seconds):
    """µs per 0.1 s macro step through the CLI with --record none: the wheeled framework system (7 FMUs) and the
    WheeledRobot alone at the same step (10 physics steps each), driven by constant motor commands so that its
    physics has contacts and motion too."""
    ssp = xcheck.SSP_DIR / "wheeled_framework.ssp"
    robot = xcheck.FMU_DIR / "WheeledRobot.fmu"
    drive = [f"--start-value=motor[{k}]={v}" for k, v in enumerate((0.8, 0.8, 0.5, 0.5), start=1)]
    n = max(2, round(seconds / 0.1))
    short = max(1, n // 100)

    def per_step(args):
        run = lambda steps: _timed_master([*args, "--step-size", "0.1", "--stop-time", repr(steps * 0.1),
                                           "--record", "none"])
        long_t = min(run(n) for _ in range(2))
        short_t = min(run(short) for _ in range(2))
        return max(long_t - short_t, 0.0) / (n - short) * 1e6

    return per_step([ssp]), per_step([robot, *drive])


def bench_ring_binary(steps):
    exe = xcheck.MASTER.parent / "bench_ring"
    if not exe.exists():
        return None
    p = subprocess.run([str(exe), str(xcheck.test_fmu("Passthrough")), str(steps)], capture_output=True, text=True,
                       timeout=600)
    if p.returncode != 0:
        return f"bench_ring failed: {p.stderr.strip()[-300:]}"
    m = re.search(r"Jacobi.*?([\d.]+) µs per macro step", p.stdout)
    return float(m.group(1)) if m else p.stdout.strip()


def bench_fmpy(sspf, steps):
    def run(n):
        t = time.perf_counter()
        pymaster.simulate(sspf, stop_time=n * H, step_size=H, algorithm="jacobi", record="none")
        return time.perf_counter() - t

    # Setup (unzip, load, instantiate) is subtracted with a short run; the minimum of two runs
    # each keeps a scheduling hiccup in one of them from dominating small step counts.
    short = max(1, steps // 100)
    dt = min(run(steps) for _ in range(2)) - min(run(short) for _ in range(2))
    return max(dt, 0.0) / (steps - short) * 1e6


def bench_libcosim(sspf, steps):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(str(sspf), step_size=round(H * 1e9))
    assert ex.step(1)  # initializes
    t = time.perf_counter()
    assert ex.step(steps)
    return (time.perf_counter() - t) / steps * 1e6


def bench_ecos(sspf, steps):
    from ecospy.EcosSimulation import EcosSimulation
    from ecospy.lib import EcosLib

    EcosLib.set_log_level("err")
    sim = EcosSimulation(ssp_path=str(sspf), step_size=H)
    try:
        assert sim.init(parameter_set="bench")
        sim.step(1)
        t = time.perf_counter()
        sim.step(steps)
        dt = time.perf_counter() - t
        sim.terminate()
    finally:
        sim.free()
    return dt / steps * 1e6


def bench_c(steps, tmp):
    cc = shutil.which(os.environ.get("CC", "cc"))
    if not cc:
        raise RuntimeError("no C compiler (cc) for the C floor")
    exe = tmp / "c_floor"
    subprocess.run([cc, "-O2", "-o", str(exe), str(HERE / "c_floor.c"), "-ldl"], check=True)
    fmu = xcheck.test_fmu("Passthrough")
    unz = tmp / "passthrough"
    with zipfile.ZipFile(fmu) as z:
        z.extractall(unz)
        md = z.read("modelDescription.xml").decode()
    guid = re.search(r'guid="([^"]+)"', md).group(1)
    so = unz / "binaries" / "linux64" / "Passthrough.so"
    p = subprocess.run([str(exe), str(so), guid, (unz / "resources").as_uri(), str(steps), repr(H)],
                       capture_output=True, text=True, check=True, timeout=600)
    return float(re.search(r"us_per_step=([\d.]+)", p.stdout).group(1))


def main(argv=None):
    ap = argparse.ArgumentParser(description="µs per macro step of five masters on a ring of six Passthroughs")
    ap.add_argument("--steps", type=int, default=20000, help="macro steps for the native masters")
    ap.add_argument("--python-steps", type=int, default=None, help="macro steps for fmpy (default steps/10)")
    ap.add_argument("--cli-steps", type=int, default=None, help="macro steps for `master simulate` (default 50 x steps)")
    ap.add_argument("--wheeled-seconds", type=float, default=60.0, help="simulated seconds of the wheeled comparison")
    a = ap.parse_args(argv)
    steps = max(a.steps, 20)
    psteps = max(a.python_steps or steps // 10, 20)
    with tempfile.TemporaryDirectory(prefix="bench_masters_") as d:
        tmp = pathlib.Path(d)
        sspf = ring(tmp / "ring")
        results = {}
        results["C floor (direct FMI calls)"] = bench_c(steps, tmp)
        cli = {rec: bench_master(sspf, a.cli_steps or steps * 50, tmp, rec) for rec in ("none", "outputs", "all")}
        results["master simulate --record none"] = cli["none"][0]
        br = bench_ring_binary(steps)
        if isinstance(br, float):
            results["master bench_ring (in-process)"] = br
        elif br:
            print(br)
        results["libcosimpy"] = bench_libcosim(sspf, steps)
        results["ecospy"] = bench_ecos(sspf, steps)
        results["fmpy FMU2Slave loop (pymaster)"] = bench_fmpy(sspf, psteps)
    floor = results["C floor (direct FMI calls)"]
    print(f"ring of {N_FMUS} Passthrough FMUs, Jacobi, h = {H}: {steps} macro steps ({psteps} for fmpy)")
    print(f"{'master':<34} {'µs/macro step':>14} {'µs/FMU step':>12} {'× C floor':>10}")
    for name, us in results.items():
        ratio = us / floor if floor > 0 else float("inf")
        print(f"{name:<34} {us:>14.3f} {us / N_FMUS:>12.3f} {ratio:>10.1f}")
    inproc = results.get("master bench_ring (in-process)")
    if isinstance(inproc, float) and inproc > 0:
        print(f"CLI --record none / in-process: {results['master simulate --record none'] / inproc:.2f}")
    none = cli["none"][0]
    for rec in ("outputs", "all"):
        us, cols = cli[rec]
        cost = (us - none) / cols * 1e3 if cols else float("nan")
        print(f"recording {rec:<8} {cols:>3} values: {us:8.3f} µs/step, {cost:6.1f} ns per value per step")
    if a.wheeled_seconds > 0:
        fw, alone = bench_wheeled(a.wheeled_seconds)
        print(f"wheeled framework system {fw:8.2f} µs/step, WheeledRobot alone {alone:8.2f} µs/step: "
              f"{fw / alone if alone > 0 else float('inf'):.2f}x")
    return results


if __name__ == "__main__":
    main()
