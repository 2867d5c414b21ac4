"""One ecospy run in a process of its own, for test_other_masters.run_ecos: ecospy's oneTBB can crash its
process at exit (test_ecospy_exit_race.py), so no test runs ecospy in the pytest process.

Standard input: a JSON object {"ssp", "h", "n", "parameter_set", "plan": [[column, ecos name, type], ...]}. Prints one
line "RESULT <json>": {"time": [...], column: [...]} after init and after each of n steps (floats as repr, so the
values arrive bit for bit)."""

import json
import sys


def main():
    spec = json.loads(sys.stdin.read())
    from ecospy.EcosSimulation import EcosSimulation
    from ecospy.lib import EcosLib

    EcosLib.set_log_level("err")
    sim = EcosSimulation(ssp_path=spec["ssp"], step_size=spec["h"])
    try:
        if not sim.init(parameter_set=spec["parameter_set"]):
            sys.exit(f"ecos init failed: {EcosLib.get_last_error()}")
        get = {"Real": sim.get_real, "Integer": sim.get_integer, "Boolean": sim.get_bool}
        plan = [(c, ident, get[ty]) for c, ident, ty in spec["plan"]]
        out = {"time": [], **{c: [] for c, _, _ in plan}}

        def sample():
            out["time"].append(sim.get_time())
            for c, ident, g in plan:
                out[c].append(float(g(ident)))

        sample()
        for _ in range(spec["n"]):
            sim.step()
            sample()
        sim.terminate()
    finally:
        sim.free()
    print("RESULT " + json.dumps(out), flush=True)


if __name__ == "__main__":
    main()
