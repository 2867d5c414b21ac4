"""A finding about the pinned ecospy 0.7.2 and its oneTBB (tbb 2023.2.0), with ecospy alone in the process and a
third-party FMU (crane-fmu's HarmonicOscillator6D, a pythonfmu FMU): ecos steps its instances with
`std::execution::par`, so oneTBB starts a worker thread. At exit that worker, the last user of TBB's RML server,
releases TBB's resources (`private_worker::run` -> `__TBB_InitOnce::remove_ref` -> `governor::release_resources`
-> `dynamic_unlink_all` -> `dlclose` of libtbbmalloc and libtcm) while the main thread is already in `exit()`'s
`_dl_fini`, calling the other libraries' destructors. The dlclose changes the loader's lists and the heap under
them: now and then the process ends with glibc's "corrupted double-linked list" (SIGABRT) or with SIGSEGV in
libtcm's static hwloc topology destructor (libtcm and libhwloc unmapped under it), after everything was printed.
What the core files showed is in docs/testing.md. This is why the tests run ecospy in child processes only
(ecos_child.py). The test shows the race: in one of at most 40 runs the loader's debug output
(`LD_DEBUG=files`) has TBB's dlclose after exit began calling destructors and before it called libtbb's. It
fails once oneTBB finishes (or skips) that work before exit, and then the child processes can go."""

import os
import subprocess
import sys

REPRO = """
import pathlib, sysconfig
from ecospy.EcosSimulation import EcosSimulation
from ecospy.EcosSimulationStructure import EcosSimulationStructure
from ecospy.lib import EcosLib

EcosLib.set_log_level("err")
fmu = pathlib.Path(sysconfig.get_paths()["purelib"]) / "examples" / "HarmonicOscillator6D.fmu"
s = EcosSimulationStructure()
s.add_model("a", str(fmu))
s.add_model("b", str(fmu))
sim = EcosSimulation(structure=s, step_size=0.01)
assert sim.init()
for _ in range(20):
    sim.step()
sim.terminate()
sim.free()
print("done", flush=True)
"""


def dlclose_after_exit_began(loader_log: str) -> list[str]:
    """The files closed (LD_DEBUG=files output) after exit's _dl_fini called its first destructor and before it
    called libtbb's own: so not by libtbb's destructor, by another thread while the main one runs _dl_fini."""
    lines = loader_log.splitlines()
    first = next((i for i, line in enumerate(lines) if "calling fini:" in line), len(lines))
    tbb = next((i for i, line in enumerate(lines) if "calling fini:" in line and "/libtbb.so" in line), len(lines))
    return [line.split("closing file=", 1)[1] for line in lines[first:tbb] if "closing file=" in line]


def test_ecospys_tbb_worker_dlcloses_while_the_process_exits(tmp_path):
    # About one child in four shows it here (12 runs of this test needed 1 to 8), so 40 leave no real chance to miss.
    outcomes = []
    for _ in range(40):
        p = subprocess.run([sys.executable, "-c", REPRO], capture_output=True, text=True, timeout=120, cwd=tmp_path,
                           env={**os.environ, "LD_DEBUG": "files"})
        assert p.stdout.splitlines()[:1] == ["done"], (p.returncode, p.stdout, p.stderr[-4000:])
        closed = dlclose_after_exit_began(p.stderr)
        outcomes.append((p.returncode, closed))
        if closed:
            break
    # TBB's own libraries, closed by its worker while the main thread runs the destructors of exit.
    assert any("libtbbmalloc" in c or "libtcm" in c for _, closed in outcomes for c in closed), outcomes


def test_no_test_imports_ecospy_in_the_pytest_process():
    """ecospy is imported only by its child scripts (ecos_child.py, or code passed to `python -c`), never by a
    module pytest imports."""
    import ast
    import pathlib

    found = []
    for path in sorted(pathlib.Path(__file__).parent.glob("*.py")):
        if path.name == "ecos_child.py":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            found += [f"{path.name}:{node.lineno}: {n}" for n in names if n.split(".")[0] == "ecospy"]
    assert not found, found
