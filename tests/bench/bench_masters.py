#!/usr/bin/env python3
"""Benchmark: the same ring of six Passthrough FMUs (p_i.y -> p_(i+1).u, Jacobi, h = 0.1 s) in several masters,
printing microseconds per macro step as min / median / max over interleaved repeats, and every comparison as a
ratio of runs made side by side (within one repeat), again min / median / max over the repeats.

The masters (each run is long enough to dwarf start-up, and start-up is removed from every figure):

  1. the C floor: tests/bench/c_floor.c, compiled once with cc, calling fmi2SetReal/fmi2DoStep/fmi2GetReal of the
     six instances directly, the least any master can do (in-process timer);
  2. our master: `master simulate ring.ssp --record none -q` (wall time of a long run minus a run of 1/100 of
     the steps, so loading, unzipping, initialization and exit cancel out);
  3. its in-process loop `bench_ring` (Jacobi line; in-process timer), if built: `--bench-ring PATH`, else
     $GOS_BENCH_RING, else next to the master program;
  4. recording: `master simulate` with the default outputs and with `--record all` into a CSV file (long minus
     short), as ns per recorded value and step beyond `--record none` of the same repeat;
  5. libcosimpy: CosimExecution.from_ssp_file + step(n) (libcosim's fixed-step Jacobi, threaded; timer around
     step(n));
  6. ecospy: EcosSimulation(ssp_path=..., step_size=...).step(n) (timer around step(n));
  7. fmpy: the Python loop of tests/python/pymaster.py on FMU2Slave (long minus short);
  8. the wheeled framework system (7 FMUs) against the WheeledRobot alone (constant motor commands, so that its
     physics has contacts and motion too), both `master simulate --record none`, 0.1 s steps (long minus short);
  9. isolation: `master simulate ring.ssp --record none --isolate all` (six child processes; --iso-steps, default
     steps / 100) against in-process, per isolated FMU and macro step, and the wheeled framework system with
     `--isolate plant` against in-process.

Interleaving: repeat k runs every master once, then repeat k+1 runs them all again; every other repeat runs them
in reverse order, so a drift of the machine's load hits both sides of a comparison alike. The Python masters run
in child processes (a fresh interpreter each, no thread pool of one left behind for the next). A change of load
during a repeat shows in the spread; the ratios, taken inside one repeat, are the figures to quote.

How to run (after `cargo xtask fmus` or `cargo xtask test`, which build target/fmu-test/Passthrough.fmu,
target/release/master and the pinned target/venv):

    target/venv/bin/python tests/bench/bench_masters.py                    # 5 repeats, 4 to 6 minutes
    target/venv/bin/python tests/bench/bench_masters.py --repeats 3 --steps 2000000   # about a minute
    GOS_TARGET_DIR=/other/target python tests/bench/bench_masters.py --repeats 1 --steps 50 --wheeled-seconds 1

Defaults per run: 10^7 macro steps for the C floor, `master simulate` and bench_ring (--steps; 2.5 to 6 s each),
10^6 for the recording runs (--record-steps, default steps / 10: `--record all` writes about 0.6 GB of CSV,
deleted after each run), 4 * 10^5 for libcosimpy and ecospy (--lib-steps, steps / 25), 4 * 10^4 for fmpy
(--fmpy-steps, steps / 250), 1200 simulated seconds (12,000 steps) of the wheeled pair (--wheeled-seconds).
Start-up (loading, unzipping, initializing: tens of milliseconds) is then below a percent of every run. On the
2-core development machine, loaded by other work, a repeat took 37 to 85 s, the default run
220 and 356 s (load average 4-6 and 6-7).

It is not part of the test suite (timings are not assertions); tests/python/test_bench_smoke.py runs it with a
few steps to keep every path working. Needs cc and the pinned Python tools; target/venv/lib (ecospy's oneTBB) is
put on the children's LD_LIBRARY_PATH when it is there. --json PATH writes every sample of every repeat.
"""

import argparse
import json
import os
import pathlib
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
import zipfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))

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


def short_of(n):
    """The steps of the short run whose time is subtracted from the long run's."""
    return max(1, n // 100)


def long_minus_short(run, n):
    """µs per step of `run(steps)` (returning seconds) with start-up removed: a long run minus a short one."""
    s = short_of(n)
    short_t = run(s)
    long_t = run(n)
    return (long_t - short_t) / (n - s) * 1e6


# ---------------------------------------------------------------------------------------------------------------
# `master simulate`


def _timed_master(args):
    t = time.perf_counter()
    xcheck.run_master(["simulate", *map(str, args), "-q"])
    return time.perf_counter() - t


def bench_cli(sspf, steps, tmp, record="none", extra=()):
    """µs per macro step of `master simulate ring.ssp` (long minus short), and the number of recorded values
    per row (0 for --record none)."""
    out = tmp / f"m_{record}.csv"
    columns = 0

    def run(n):
        nonlocal columns
        args = [sspf, "--stop-time", repr(n * H), "--step-size", repr(H), "--algorithm", "jacobi", "--output", out]
        if record != "outputs":
            args += ["--record", record]
        dt = _timed_master([*args, *extra])
        if record != "none":
            with open(out) as f:
                columns = f.readline().count(",")  # the values beside `time`
            out.unlink()
        return dt

    return long_minus_short(run, steps), columns


def bench_wheeled(which, seconds, extra=()):
    """µs per 0.1 s macro step through the CLI with --record none (long minus short): the wheeled framework
    system (7 FMUs) or the WheeledRobot alone at the same step (10 physics steps each) under constant motor
    commands."""
    if which == "framework":
        args = [xcheck.SSP_DIR / "wheeled_framework.ssp"]
    else:
        drive = [f"--start-value=motor[{k}]={v}" for k, v in enumerate((0.8, 0.8, 0.5, 0.5), start=1)]
        args = [xcheck.FMU_DIR / "WheeledRobot.fmu", *drive]
    n = max(2, round(seconds / 0.1))
    return long_minus_short(lambda steps: _timed_master([*args, "--step-size", "0.1", "--stop-time",
                                                         repr(steps * 0.1), "--record", "none", *extra]), n)


# ---------------------------------------------------------------------------------------------------------------
# bench_ring and the C floor (in-process timers)


def bench_ring_exe(arg):
    exe = pathlib.Path(arg or os.environ.get("GOS_BENCH_RING") or xcheck.MASTER.parent / "bench_ring")
    return exe if exe.exists() else None


def bench_ring(exe, steps):
    p = subprocess.run([str(exe), str(xcheck.test_fmu("Passthrough")), str(steps)], capture_output=True, text=True,
                       timeout=1200)
    if p.returncode != 0:
        raise RuntimeError(f"{exe} failed: {p.stderr.strip()[-300:]}")
    m = re.search(r"Jacobi.*? in ([\d.]+) s = ([\d.]+) µs per macro step", p.stdout)
    if not m:
        raise RuntimeError(f"unexpected output of {exe}: {p.stdout.strip()}")
    # The finer of the two printed figures (both to 3 decimals): seconds for long runs, µs for short ones.
    secs, us = float(m.group(1)), float(m.group(2))
    return secs / steps * 1e6 if secs >= 1.0 else us


class CFloor:
    def __init__(self, tmp):
        cc = shutil.which(os.environ.get("CC", "cc"))
        if not cc:
            raise RuntimeError("no C compiler (cc) for the C floor")
        self.exe = tmp / "c_floor"
        subprocess.run([cc, "-O2", "-o", str(self.exe), str(HERE / "c_floor.c"), "-ldl"], check=True)
        unz = tmp / "passthrough"
        with zipfile.ZipFile(xcheck.test_fmu("Passthrough")) as z:
            z.extractall(unz)
            md = z.read("modelDescription.xml").decode()
        self.guid = re.search(r'guid="([^"]+)"', md).group(1)
        self.so = unz / "binaries" / "linux64" / "Passthrough.so"
        self.resources = (unz / "resources").as_uri()

    def __call__(self, steps):
        p = subprocess.run([str(self.exe), str(self.so), self.guid, self.resources, str(steps), repr(H)],
                           capture_output=True, text=True, check=True, timeout=1200)
        return float(re.search(r"us_per_step=([\d.]+)", p.stdout).group(1))


# ---------------------------------------------------------------------------------------------------------------
# The Python masters, each run in a child process (`bench_masters.py --child NAME SSP STEPS` prints µs per step)


def child_fmpy(sspf, steps):
    import pymaster

    def run(n):
        t = time.perf_counter()
        pymaster.simulate(sspf, stop_time=n * H, step_size=H, algorithm="jacobi", record="none",
                           time_grid="multiply")  # t0 + n h: 20,000 sums of 0.1 drift past the stop time
        return time.perf_counter() - t

    run(short_of(steps))  # imports and first-call costs out of the way
    return long_minus_short(run, steps)


def child_libcosim(sspf, steps):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.ERROR)
    ex = CosimExecution.from_ssp_file(str(sspf), step_size=round(H * 1e9))
    assert ex.step(1)  # initializes
    t = time.perf_counter()
    assert ex.step(steps)
    return (time.perf_counter() - t) / steps * 1e6


def child_ecos(sspf, steps):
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


CHILDREN = {"fmpy": child_fmpy, "libcosimpy": child_libcosim, "ecospy": child_ecos}


def child_env():
    env = dict(os.environ)
    lib = pathlib.Path(sys.prefix) / "lib"
    if any(lib.glob("libtbb.so*")):
        env["LD_LIBRARY_PATH"] = os.pathsep.join(p for p in (str(lib), env.get("LD_LIBRARY_PATH")) if p)
    return env


def bench_child(name, sspf, steps):
    p = subprocess.run([sys.executable, __file__, "--child", name, str(sspf), str(steps)], capture_output=True,
                       text=True, env=child_env(), timeout=1800)
    # ecospy's child may die at exit after printing its figure: oneTBB's race at exit
    # (tests/python/test_ecospy_exit_race.py).
    died_at_exit = name == "ecospy" and p.returncode in (-signal.SIGSEGV, -signal.SIGABRT) and p.stdout.strip()
    if p.returncode != 0 and not died_at_exit:
        raise RuntimeError(f"{name} failed:\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    return float(p.stdout.strip().splitlines()[-1])


# ---------------------------------------------------------------------------------------------------------------
# Figures


LABELS = {
    "c": "C floor (direct FMI calls)",
    "cli": "master simulate --record none",
    "ring": "master bench_ring (in-process)",
    "rec_outputs": "master simulate, default outputs",
    "rec_all": "master simulate --record all",
    "libcosimpy": "libcosimpy",
    "ecospy": "ecospy",
    "fmpy": "fmpy FMU2Slave loop (pymaster)",
    "wheeled_framework": "wheeled framework system (7 FMUs)",
    "wheeled_alone": "WheeledRobot alone",
    "cli_isolated": "master simulate --record none --isolate all",
    "wheeled_isolated": "wheeled framework system, plant isolated",
}


def stats(xs):
    xs = [x for x in xs if x is not None]
    return (min(xs), statistics.median(xs), max(xs)) if xs else None


def fmt_row(label, xs, digits=3, width=50):
    s = stats(xs)
    if s is None:
        return None
    return f"{label:<{width}} " + " ".join(f"{v:>10.{digits}f}" for v in s)


def ratio(a, b):
    return a / b if b else float("nan")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=5, help="interleaved repeats (default 5)")
    ap.add_argument("--steps", type=int, default=10_000_000,
                    help="macro steps per run of the C floor, master simulate and bench_ring (default 10^7)")
    ap.add_argument("--record-steps", type=int, default=None, help="steps of the recording runs (default steps/10)")
    ap.add_argument("--lib-steps", type=int, default=None, help="steps of libcosimpy and ecospy (default steps/25)")
    ap.add_argument("--fmpy-steps", type=int, default=None, help="steps of the fmpy loop (default steps/250)")
    ap.add_argument("--wheeled-seconds", type=float, default=1200.0,
                    help="simulated seconds of the wheeled pair per run, 0 to leave it out (default 1200)")
    ap.add_argument("--iso-steps", type=int, default=None,
                    help="steps of the --isolate all ring (default steps/100)")
    ap.add_argument("--bench-ring", default=None, help="the bench_ring program (default $GOS_BENCH_RING, else "
                                                       "next to the master program)")
    ap.add_argument("--json", type=pathlib.Path, default=None, help="write every sample to this file")
    ap.add_argument("--child", nargs=3, metavar=("NAME", "SSP", "STEPS"), help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.child:
        name, sspf, steps = a.child
        print(repr(CHILDREN[name](pathlib.Path(sspf), int(steps))), flush=True)
        return None

    steps = max(a.steps, 20)
    rec_steps = max(a.record_steps or steps // 10, 20)
    lib_steps = max(a.lib_steps or steps // 25, 20)
    fmpy_steps = max(a.fmpy_steps or steps // 250, 20)
    iso_steps = max(a.iso_steps or steps // 100, 20)
    ring_exe = bench_ring_exe(a.bench_ring)
    samples = {k: [] for k in LABELS}
    columns = {}
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="bench_masters_") as d:
        tmp = pathlib.Path(d)
        sspf = ring(tmp / "ring")
        c_floor = CFloor(tmp)
        runs = [("c", lambda: c_floor(steps)),
                ("cli", lambda: bench_cli(sspf, steps, tmp)[0])]
        if ring_exe:
            runs.append(("ring", lambda: bench_ring(ring_exe, steps)))

        def rec(which):
            us, columns[which] = bench_cli(sspf, rec_steps, tmp, which)
            return us

        runs += [("rec_outputs", lambda: rec("outputs")),
                 ("rec_all", lambda: rec("all")),
                 ("libcosimpy", lambda: bench_child("libcosimpy", sspf, lib_steps)),
                 ("ecospy", lambda: bench_child("ecospy", sspf, lib_steps)),
                 ("fmpy", lambda: bench_child("fmpy", sspf, fmpy_steps)),
                 ("cli_isolated", lambda: bench_cli(sspf, iso_steps, tmp, extra=("--isolate", "all"))[0])]
        if a.wheeled_seconds > 0:
            runs += [("wheeled_framework", lambda: bench_wheeled("framework", a.wheeled_seconds)),
                     ("wheeled_alone", lambda: bench_wheeled("alone", a.wheeled_seconds)),
                     ("wheeled_isolated", lambda: bench_wheeled("framework", a.wheeled_seconds,
                                                                ("--isolate", "plant")))]
        bench_cli(sspf, 100, tmp)  # warm the page cache (master, FMUs) before the first repeat
        for k in range(a.repeats):
            t0 = time.perf_counter()
            for key, fn in (runs if k % 2 == 0 else runs[::-1]):
                samples[key].append(fn())
            print(f"repeat {k + 1}/{a.repeats}: {time.perf_counter() - t0:.1f} s", file=sys.stderr, flush=True)

    def per_repeat(f, *keys):
        """f of the samples of `keys` from the same repeat, one value per repeat."""
        if not all(samples[k] for k in keys):
            return []
        return [f(*vals) for vals in zip(*(samples[k] for k in keys))]

    print(f"ring of {N_FMUS} Passthrough FMUs, Jacobi, h = {H} s; {a.repeats} interleaved repeats "
          f"({time.perf_counter() - started:.0f} s); start-up removed")
    print(f"steps per run: {steps} (C floor, master simulate, bench_ring), {rec_steps} (recording), "
          f"{lib_steps} (libcosimpy, ecospy), {fmpy_steps} (fmpy)"
          + (f", {max(2, round(a.wheeled_seconds / 0.1))} x 0.1 s (wheeled)" if a.wheeled_seconds > 0 else ""))
    if not ring_exe:
        print("bench_ring not found (build it: cargo build --release -p master --bin bench_ring, or --bench-ring "
              "PATH): its rows are left out")
    print()
    print(f"{'µs per macro step':<50} {'min':>10} {'median':>10} {'max':>10}")
    for key, label in LABELS.items():
        if key.startswith("rec_") and key[4:] in columns:
            label = f"{label} ({columns[key[4:]]} values)"
        row = fmt_row(label, samples[key])
        if row:
            print(row)
    print()
    print(f"{'ratios of runs side by side (same repeat)':<50} {'min':>10} {'median':>10} {'max':>10}")
    ratios = [("master simulate / C floor", ("cli", "c")),
              ("bench_ring (in-process) / C floor", ("ring", "c")),
              ("master simulate / bench_ring (CLI / in-process)", ("cli", "ring")),
              ("libcosimpy / C floor", ("libcosimpy", "c")),
              ("ecospy / C floor", ("ecospy", "c")),
              ("fmpy loop / C floor", ("fmpy", "c")),
              ("default outputs / --record none", ("rec_outputs", "cli")),
              ("--record all / --record none", ("rec_all", "cli")),
              ("wheeled framework system / WheeledRobot alone", ("wheeled_framework", "wheeled_alone")),
              ("--isolate all / in-process (master simulate)", ("cli_isolated", "cli")),
              ("wheeled framework, plant isolated / in-process", ("wheeled_isolated", "wheeled_framework"))]
    for label, keys in ratios:
        row = fmt_row(label, per_repeat(ratio, *keys))
        if row:
            print(row)
    print()
    print(f"{'recording cost, ns per value and step (same repeat)':<50} {'min':>10} {'median':>10} {'max':>10}")
    for which in ("outputs", "all"):
        cols = columns.get(which, 0)
        label = f"default outputs ({cols} values)" if which == "outputs" else f"--record all ({cols} values)"
        row = fmt_row(label, per_repeat(lambda r, n: (r - n) / cols * 1e3 if cols else float("nan"),
                                        f"rec_{which}", "cli"), digits=2)
        if row:
            print(row)
    print()
    row = fmt_row("--isolate all, µs per isolated FMU and step", per_repeat(lambda i, c: (i - c) / N_FMUS,
                                                                              "cli_isolated", "cli"), digits=2)
    if row:
        print(f"{'isolation cost (same repeat)':<50} {'min':>10} {'median':>10} {'max':>10}")
        print(row)
    if a.json:
        a.json.write_text(json.dumps({"steps": steps, "record_steps": rec_steps, "lib_steps": lib_steps,
                                      "fmpy_steps": fmpy_steps, "wheeled_seconds": a.wheeled_seconds,
                                      "columns": columns, "samples": samples}, indent=1))
    return samples


if __name__ == "__main__":
    main()
