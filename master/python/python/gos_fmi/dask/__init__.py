"""Run the master's experiments and sweeps as trial jobs on Dask distributed.

The master does the work; this module only splits it: it asks the master for the plan
(`--plan`: output folder, trials, sweep points), runs one `master ... --trial-range A..B` per
chunk on the Dask workers, gathers the chunks' output folders, and merges them with
`master experiment merge` (and `master sweep --collect`). The merged files are the files of a
one-process run, byte for byte. Workers get the master binary and the packaged systems as one
archive scattered to them, or use a path they share (`--shared`).
"""

from __future__ import annotations

import argparse
import ctypes
import logging
import hashlib
import io
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import tarfile
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]


class RunnerError(Exception):
    """A failure reported as one line `error: ...` and exit status 1."""


# --------------------------------------------------------------------------- worker side

def _die_with_parent():
    # A master whose worker was killed must not run on as an orphan (Linux: PR_SET_PDEATHSIG).
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)
    except (OSError, AttributeError):
        pass


def _unpack_bundle(bundle: bytes) -> pathlib.Path:
    """Extracts the master and systems once per worker machine, keyed by their hash."""
    digest = hashlib.sha256(bundle).hexdigest()[:16]
    dest = pathlib.Path(tempfile.gettempdir()) / f"gos_dask-{digest}"
    if not (dest / "master").exists():
        tmp = pathlib.Path(tempfile.mkdtemp(prefix=f"gos_dask-{digest}-"))
        with tarfile.open(fileobj=io.BytesIO(bundle), mode="r:gz") as tar:
            tar.extractall(tmp, filter="data")
        (tmp / "master").chmod(0o755)
        try:
            tmp.rename(dest)
        except OSError:  # another worker process of this machine was first
            shutil.rmtree(tmp, ignore_errors=True)
    return dest


def run_chunk(bundle, master: str, systems: str, argv: list, threads: int) -> dict:
    """Runs one trial chunk on a worker; returns its output folder as a tar.gz and timings."""
    t0 = time.perf_counter()
    if bundle is not None:
        home = _unpack_bundle(bundle)
        master, systems = str(home / "master"), str(home / "ssp")
    out = pathlib.Path(tempfile.mkdtemp(prefix="gos_dask_chunk-"))
    try:
        cmd = [master, *argv, "--systems", systems, "--jobs", str(threads), "--out", str(out / "part")]
        t1 = time.perf_counter()
        p = subprocess.run(cmd, capture_output=True, text=True, preexec_fn=_die_with_parent)
        master_s = time.perf_counter() - t1
        if p.returncode != 0:
            lines = [l for l in p.stderr.splitlines() if l.startswith("error:")] or p.stderr.splitlines()[-1:]
            raise RuntimeError(f"master {' '.join(argv)} exited with {p.returncode}: "
                               f"{lines[0] if lines else ''}")
        buf = io.BytesIO()
        with tarfile.open(fileobj=buf, mode="w:gz", compresslevel=1) as tar:
            tar.add(out / "part", arcname="part")
        return {"tar": buf.getvalue(), "master_s": master_s,
                "task_s": time.perf_counter() - t0, "host": os.uname().nodename, "pid": os.getpid()}
    finally:
        shutil.rmtree(out, ignore_errors=True)


# --------------------------------------------------------------------------- client side

# Options the runner sets per chunk itself: dropped from the user's arguments.
_OWN = {"--out": True, "--trial-range": True, "--trials": True, "--jobs": True, "--systems": True, "--plan": False}


def strip_args(args: list) -> list:
    """The experiment arguments without those the runner sets per chunk."""
    out, skip = [], False
    for a in args:
        if skip:
            skip = False
            continue
        name = a.split("=", 1)[0]
        if name in _OWN:
            skip = _OWN[name] and "=" not in a
            continue
        out.append(a)
    return out


def chunks(first: int, trials: int, size: int):
    """[(a, b)] covering first..first+trials in pieces of `size` trials."""
    return [(a, min(a + size, first + trials)) for a in range(first, first + trials, size)]


def _master(master: str, args: list) -> subprocess.CompletedProcess:
    p = subprocess.run([master, *args], capture_output=True, text=True)
    if p.returncode != 0:
        lines = [l for l in p.stderr.splitlines() if l.startswith("error:")]
        msg = lines[0][len("error:"):].strip() if lines else (p.stderr.strip().splitlines() or ["?"])[-1]
        raise RunnerError(f"master {args[0]} {args[1] if len(args) > 1 else ''}: {msg}")
    return p


def _bundle(master: pathlib.Path, systems: pathlib.Path) -> bytes:
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz", compresslevel=1) as tar:
        tar.add(master, arcname="master")
        for ssp in sorted(systems.glob("*.ssp")):
            tar.add(ssp, arcname=f"ssp/{ssp.name}")
    return buf.getvalue()


def _client(args):
    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        try:
            return Client(args.scheduler, timeout=args.connect_timeout), None
        except (OSError, TimeoutError, ValueError) as e:
            raise RunnerError(f"cannot reach the Dask scheduler at {args.scheduler}: {e}") from None
    cluster = LocalCluster(n_workers=args.local, threads_per_worker=1, processes=True,
                           host="127.0.0.1", dashboard_address=None,
                           silence_logs=logging.CRITICAL)
    return Client(cluster), cluster


def run(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m gos_dask",
        description="Run `master experiment|sweep ...` as trial chunks on Dask distributed.")
    where = ap.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="a running Dask scheduler")
    where.add_argument("--local", type=int, metavar="N", help="a LocalCluster of N worker processes")
    ap.add_argument("--chunk", type=int, default=1, metavar="TRIALS", help="trials per job (default 1)")
    ap.add_argument("--threads", type=int, default=1, help="master threads per job (default 1)")
    ap.add_argument("--retries", type=int, default=3, help="reruns of a failed job (default 3)")
    ap.add_argument("--master", type=pathlib.Path,
                    default=pathlib.Path(os.environ.get("GOS_MASTER", ROOT / "target/release/master")))
    ap.add_argument("--systems", type=pathlib.Path,
                    default=pathlib.Path(os.environ.get("GOS_TARGET_DIR", ROOT / "target")) / "ssp")
    ap.add_argument("--shared", action="store_true",
                    help="the workers see --master and --systems at the same paths (no upload)")
    ap.add_argument("--connect-timeout", type=float, default=10.0, metavar="S")
    ap.add_argument("command", choices=["experiment", "sweep"])
    ap.add_argument("args", nargs=argparse.REMAINDER,
                    help="wheeled|hand and the master's options (--trials, --set, --vary, --out, ...)")
    a = ap.parse_args(argv)
    try:
        return _run(a)
    except RunnerError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130


def _run(a) -> int:
    started = time.perf_counter()
    if a.chunk < 1:
        raise RunnerError("--chunk must be at least 1")
    master, systems = a.master.resolve(), a.systems.resolve()
    if not master.is_file():
        raise RunnerError(f"{master}: no master binary (cargo xtask fmus builds it; or --master PATH)")
    if not (systems / "wheeled_framework.ssp").is_file():
        raise RunnerError(f"{systems}: no packaged systems (cargo xtask fmus; or --systems DIR)")
    if not a.args or a.args[0] not in ("wheeled", "hand"):
        raise RunnerError(f"{a.command}: expected wheeled or hand, then the master's options")
    plan = json.loads(_master(str(master), [a.command, *a.args, "--systems", str(systems), "--plan"]).stdout)
    rest = strip_args(a.args)
    out = pathlib.Path(plan["out"]).resolve()
    jobs = []  # (point index or None, dir, a, b)
    for p in plan["points"]:
        for lo, hi in chunks(plan["first_trial"], plan["trials"], a.chunk):
            jobs.append((p["index"], pathlib.Path(p["dir"]).resolve(), lo, hi))

    t_cluster = time.perf_counter()
    client, cluster = _client(a)
    staging = out.parent / f".{out.name}.parts-{os.getpid()}"
    try:
        import cloudpickle
        from dask.distributed import as_completed
        from tqdm import tqdm

        # Workers on other machines need not have this module: its functions travel by value.
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
        workers = len(client.scheduler_info().get("workers", {}))
        t_ready = time.perf_counter()
        if a.shared:
            bundle = None
        else:
            bundle = client.scatter(_bundle(master, systems), broadcast=True)
        futures = {}
        for point, _, lo, hi in jobs:
            argv = [a.command, *rest]
            if point is not None:
                argv += ["--point", str(point)]
            argv += ["--trial-range", f"{lo}..{hi}"]
            key = f"gos-chunk-{'e' if point is None else point}-{lo}-{hi}-{os.getpid()}"
            f = client.submit(run_chunk, bundle, str(master), str(systems), argv, a.threads,
                              key=key, retries=a.retries, pure=False)
            futures[f] = (point, lo, hi)
        staging.mkdir(parents=True)
        timings = []
        bar = tqdm(total=len(futures), unit="chunk", file=sys.stderr, disable=None,
                   desc=f"{a.command} {a.args[0]}")
        for f in as_completed(futures):
            point, lo, hi = futures[f]
            # `result()`, not the status: a chunk that finished on a worker killed before its
            # result was fetched is "lost" and computed again, and `result()` waits for that.
            try:
                r = f.result()
            except Exception as err:
                for g in futures:
                    g.cancel()
                raise RunnerError(f"chunk trials {lo}..{hi}"
                                  f"{'' if point is None else f' of point {point}'}: {err}") from err
            d = staging / f"p{'e' if point is None else point}_{lo:04}_{hi:04}"
            d.mkdir()
            with tarfile.open(fileobj=io.BytesIO(r["tar"]), mode="r:gz") as tar:
                tar.extractall(d, filter="data")
            timings.append({"point": point, "trials": [lo, hi], "master_s": r["master_s"],
                            "task_s": r["task_s"], "host": r["host"], "bytes": len(r["tar"])})
            bar.update(1)
        bar.close()
        t_computed = time.perf_counter()
        by_point = {}
        for point, d, lo, hi in jobs:
            by_point.setdefault((point, d), []).append(
                str(staging / f"p{'e' if point is None else point}_{lo:04}_{hi:04}" / "part"))
        for (point, d), parts in by_point.items():
            _master(str(master), ["experiment", "merge", *parts, "--out", str(d)])
        if plan["kind"] == "sweep":
            _master(str(master), ["sweep", *rest, "--systems", str(systems), "--out", str(out), "--collect"])
        t_done = time.perf_counter()
    finally:
        shutil.rmtree(staging, ignore_errors=True)
        client.close()
        if cluster is not None:
            cluster.close()
    run_info = {
        "runner": "gos_dask", "scheduler": a.scheduler or f"LocalCluster({a.local})",
        "workers": workers, "chunk_trials": a.chunk, "chunks": len(jobs),
        "wall_time_s": time.perf_counter() - started,
        "cluster_start_s": t_ready - t_cluster,
        "compute_s": t_computed - t_ready, "merge_s": t_done - t_computed,
        "per_chunk": sorted(timings, key=lambda t: (t["point"] or 0, t["trials"])),
    }
    (out / "run.json").write_text(json.dumps(run_info, indent=2) + "\n")
    print(f"results in {out} ({len(jobs)} chunks on {workers} workers, "
          f"{run_info['wall_time_s']:.1f} s)", file=sys.stderr)
    return 0
