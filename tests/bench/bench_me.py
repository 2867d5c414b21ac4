"""Model Exchange benchmark: the master's BDF (diffsol) against fmpy's CVode on the C test FMUs of
tests/test_fmu_me_c (Van der Pol mu = 1 and mu = 1000, Robertson), 10 s (or --stop-time) at relative_tolerance
1e-6, a row every 0.01 s, repeated interleaved runs. A longer --stop-time shows the cost of the integration
beside the fixed cost of a run (process start, the FMU's unpacking).

For each: wall and CPU time of `master simulate` (the whole process: start, unpack, load, run, CSV; CPU time
from the child's rusage, which the load of other processes does not inflate) and the run alone as the master
reports it, wall and CPU time of `fmpy.simulate_fmu(..., fmi_type="ModelExchange")` (the whole call, its
extraction included; numpy's BLAS limited to one thread, so that its idle threads do not count), min/median/max; each one's largest error against fmpy's CVode at rtol 1e-10 (relative
to each signal's largest magnitude); and each one's number of FMI calls, counted by the test FMU itself (it
appends them to $GOS_FMU_CALL_COUNTS at fmi2FreeInstance), the same counter for both (for fmpy it equals the
count of its fmi_call_logger, checked once per case).

With the package installed in the Python that runs this (e.g. target/wheel-venv, which the wheel tests fill), also
`gos_fmi.simulate` in the same process as fmpy's call: the two Python APIs side by side, each unpacking the FMU.

    target/venv/bin/python tests/bench/bench_me.py [--repeats N] [--stop-time S] [--json FILE]
    target/wheel-venv/bin/python tests/bench/bench_me.py ...   (with gos_fmi)
"""

import os

# Before numpy is imported: its BLAS threads would spin in fmpy's CPU time.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import json
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from fmpy import simulate_fmu

try:
    import gos_fmi
except ImportError:
    gos_fmi = None

ROOT = pathlib.Path(__file__).resolve().parents[2]
MASTER = ROOT / "target" / "release" / "master"
ME = ROOT / "target" / "fmu-me-test"
STOP = [10.0]  # --stop-time
CASES = [("Van der Pol mu=1", "VanDerPol", {"mu": 1.0}), ("Van der Pol mu=1000", "VanDerPol", {"mu": 1000.0}),
         ("Robertson", "Robertson", {})]
WHAT = ("master process", "master process CPU", "master run", "fmpy", "fmpy CPU")
RUN = re.compile(r"in \d+ steps \(([\d.]+) s\)")


def read_csv(path):
    data = np.genfromtxt(path, delimiter=",", names=True, deletechars="")
    return {n.strip('"'): data[n] for n in data.dtype.names}


def counted(run):
    """Runs `run()` with the test FMU counting its calls; gives run()'s value and the count."""
    with tempfile.TemporaryDirectory() as d:
        path = pathlib.Path(d) / "calls"
        os.environ["GOS_FMU_CALL_COUNTS"] = str(path)
        try:
            value = run()
        finally:
            del os.environ["GOS_FMU_CALL_COUNTS"]
        lines = path.read_text().split() if path.exists() else []
    if len(lines) != 2:
        sys.exit(f"the FMU reported no call count ({lines}): cargo xtask fmus-me-c")
    return value, int(lines[1])


def master(fmu, starts, out):
    args = [str(MASTER), "simulate", str(fmu), "--interface-type", "ModelExchange", "--solver", "cvode",
            "--relative-tolerance", "1e-6", "--step-size", "0.01", "--stop-time", repr(STOP[0]), "--output", str(out)]
    for k, v in starts.items():
        args += ["--start-value", f"{k}={v!r}"]
    with tempfile.TemporaryFile("w+") as log:
        t0 = time.perf_counter()
        p = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
        log.seek(0)
        text = log.read()
    if p.returncode != 0:
        sys.exit(f"{args}: exit {p.returncode}: {text}")
    m = RUN.search(text)
    cpu = usage.ru_utime + usage.ru_stime
    return wall, cpu, float(m.group(1)) if m else float("nan"), read_csv(out)


def fmpy_run(fmu, starts, rtol, **kw):
    t0, c0 = time.perf_counter(), time.process_time()
    r = simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="CVode", relative_tolerance=rtol,
                     output_interval=0.01, stop_time=STOP[0], start_values=starts, record_events=False, **kw)
    return time.perf_counter() - t0, time.process_time() - c0, r


def gos_fmi_run(fmu, starts):
    t0, c0 = time.perf_counter(), time.process_time()
    r = gos_fmi.simulate(str(fmu), fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-6,
                         output_interval=0.01, stop_time=STOP[0], start_values=starts, record_events=False)
    return time.perf_counter() - t0, time.process_time() - c0, r


def fmpy_logged_calls(fmu, starts):
    """fmpy's own count of its FMI calls (fmi_call_logger), to check the FMU's counter."""
    n = [0]

    def log(_):
        n[0] += 1
    fmpy_run(fmu, starts, 1e-6, fmi_call_logger=log)
    return n[0]


def error(got, ref):
    worst = 0.0
    for c in ref.dtype.names[1:]:
        scale = max(1e-300, float(np.max(np.abs(ref[c]))))
        worst = max(worst, float(np.max(np.abs(np.asarray(got[c]) - ref[c]))) / scale)
    return worst


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", type=pathlib.Path)
    ap.add_argument("--stop-time", type=float, default=10.0)
    a = ap.parse_args()
    STOP[0] = a.stop_time
    for p in [MASTER] + [ME / f"{c[1]}.fmu" for c in CASES]:
        if not p.exists():
            sys.exit(f"{p} is missing: cargo build --release -p master_cli && cargo xtask fmus-me-c")
    samples = {}
    with tempfile.TemporaryDirectory() as tmp:
        for label, model, starts in CASES:
            fmu = ME / f"{model}.fmu"
            _, _, ref = fmpy_run(fmu, starts, 1e-10)
            s = samples[label] = {w: [] for w in WHAT}
            for _ in range(a.repeats):
                (wall, cpu, run, ours), calls_master = counted(
                    lambda: master(fmu, starts, pathlib.Path(tmp) / "out.csv"))
                s["master process"].append(wall)
                s["master process CPU"].append(cpu)
                s["master run"].append(run)
                (t, c, theirs), calls_fmpy = counted(lambda: fmpy_run(fmu, starts, 1e-6))
                s["fmpy"].append(t)
                s["fmpy CPU"].append(c)
                if gos_fmi:
                    t, c, api = gos_fmi_run(fmu, starts)
                    s.setdefault("gos_fmi.simulate", []).append(t)
                    s.setdefault("gos_fmi.simulate CPU", []).append(c)
            s["error"] = {"master": error(ours, ref), "fmpy": error(theirs, ref)}
            if gos_fmi:
                s["error"]["gos_fmi.simulate"] = error(api, ref)
            logged = fmpy_logged_calls(fmu, starts)
            if logged != calls_fmpy:
                sys.exit(f"{label}: the FMU counted {calls_fmpy} calls of fmpy, its fmi_call_logger {logged}")
            s["calls"] = {"master": calls_master, "fmpy": calls_fmpy}
    print(f"{'case':<22}{'what':<18}{'min s':>10}{'median s':>10}{'max s':>10}")
    for label, s in samples.items():
        for what in WHAT + (("gos_fmi.simulate", "gos_fmi.simulate CPU") if gos_fmi else ()):
            xs = s[what]
            print(f"{label:<22}{what:<18}{min(xs):>10.4f}{statistics.median(xs):>10.4f}{max(xs):>10.4f}")
        med = statistics.median
        print(f"{label:<22}{'fmpy / master':<18}{med(s['fmpy']) / med(s['master process']):>10.1f} (wall)"
              f"{med(s['fmpy CPU']) / med(s['master process CPU']):>10.1f} (CPU)"
              f"{med(s['fmpy']) / max(med(s['master run']), 1e-9):>10.1f} (run)")
        if gos_fmi:
            print(f"{label:<22}{'fmpy / gos_fmi':<18}{med(s['fmpy']) / med(s['gos_fmi.simulate']):>10.1f} (wall)"
                  f"{med(s['fmpy CPU']) / med(s['gos_fmi.simulate CPU']):>10.1f} (CPU)  in one process; error "
                  f"{s['error']['gos_fmi.simulate']:.2e}")
        print(f"{label:<22}{'error vs 1e-10':<18} master {s['error']['master']:.2e}  fmpy {s['error']['fmpy']:.2e}")
        print(f"{label:<22}{'FMI calls':<18} master {s['calls']['master']}  fmpy {s['calls']['fmpy']}")
    if not gos_fmi:
        print("(gos_fmi is not installed in this Python: run it with target/wheel-venv/bin/python to compare the "
              "Python APIs)")
    if a.json:
        a.json.write_text(json.dumps(samples, indent=1))


if __name__ == "__main__":
    main()
