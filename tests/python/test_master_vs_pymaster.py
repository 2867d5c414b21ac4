"""The Rust master against pymaster.py (an independent master on fmpy's FMU2Slave, same algorithm as
docs/design.md §6): bit-identical results.

- A small system written into tmp_path: two Passthrough test FMUs, a Homeokinesis1 and a Primitives4 in a loop,
  with Real, Integer and Boolean connections and parameter bindings (Real, Boolean), in Gauss-Seidel (annotated
  order) and Jacobi, from the .ssd and from the .ssp.
- The paper's wheeled framework system (target/ssp/wheeled_framework.ssp), 600 s of simulated time at h = 0.1 s
  in its annotated Gauss-Seidel order Pre -> ctrl1..4 -> Post -> Plant: every output of every component.
"""

import pytest

import pymaster
import xcheck


def _loop(tmp_path, algorithm, order=None, stop_time=20.0):
    pt = xcheck.test_fmu("Passthrough")
    w = xcheck.SsdWriter("loop", algorithm=algorithm, order=order, stop_time=stop_time)
    w.component("drive", pt, gain=0.8, offset=0.2)
    w.component("ctrl", xcheck.fmu("Homeokinesis1"), eps=0.1, learn_bias=False)
    w.component("prim", xcheck.fmu("Primitives4"))
    w.component("echo", pt, gain=-0.7, offset=0.05)
    w.connect("drive", "y", "ctrl", "x[1]")
    w.connect("drive", "y", "prim", "x[1]")
    w.connect("ctrl", "y[1]", "prim", "x[2]")
    w.connect("ctrl", "y[1]", "echo", "u")
    w.connect("echo", "y", "prim", "x[3]")
    w.connect("prim", "y[1]", "drive", "u")
    w.connect("prim", "y[2]", "prim", "x[4]")
    w.connect("drive", "flag_out", "echo", "flag")
    w.connect("echo", "flag_out", "drive", "flag")
    w.connect("drive", "k_out", "echo", "k")
    w.connect("echo", "k_out", "drive", "k")
    ssd = w.write(tmp_path)
    return ssd, w.ssp_path(tmp_path)


@pytest.mark.parametrize("algorithm,order", [("gauss-seidel", ["drive", "ctrl", "echo", "prim"]),
                                             ("gauss-seidel", ["prim", "echo", "ctrl", "drive"]),
                                             ("jacobi", None)])
@pytest.mark.parametrize("form", ["ssd", "ssp"])
def test_small_loop_bit_identical(tmp_path, algorithm, order, form):
    ssd, sspf = _loop(tmp_path, algorithm, order)
    target = ssd if form == "ssd" else sspf
    ours = xcheck.master_simulate(target, tmp_path / "master.csv", "-q")
    ref = pymaster.simulate(target)
    cols = [c for c in ref if c != "time"]
    assert len(ours["time"]) == len(ref["time"]) == 201
    assert sorted(c for c in ours if c != "time") == sorted(cols), "the masters record different outputs"
    xcheck.assert_bit_identical(ours, ref, cols, "master", "pymaster")
    moving = [c for c in cols if len(set(ref[c])) > 2]
    assert {"ctrl.y[1]", "drive.y", "prim.y[1]"} <= set(moving), f"too little moves: {moving}"


def test_small_loop_orders_differ(tmp_path):
    """The order matters (else the order tests above could pass with an ignored order): two Gauss-Seidel
    orders and Jacobi give three different trajectories in both masters."""
    runs = {}
    for name, alg, order in [("a", "gauss-seidel", ["drive", "ctrl", "echo", "prim"]),
                             ("b", "gauss-seidel", ["prim", "echo", "ctrl", "drive"]), ("j", "jacobi", None)]:
        d = tmp_path / name
        ssd, _ = _loop(d, alg, order)
        r = xcheck.master_simulate(ssd, d / "m.csv", "-q")
        runs[name] = [r[c] for c in sorted(r) if c != "time"]
    assert runs["a"] != runs["b"] and runs["a"] != runs["j"] and runs["b"] != runs["j"]


def test_order_option_overrides_annotation(tmp_path):
    """`--order` and `--algorithm` on the command line override the SSD annotation, as pymaster's arguments do."""
    ssd, _ = _loop(tmp_path, "gauss-seidel", ["drive", "ctrl", "echo", "prim"])
    order = ["prim", "echo", "ctrl", "drive"]
    ours = xcheck.master_simulate(ssd, tmp_path / "m.csv", "-q", "--order", ",".join(order))
    ref = pymaster.simulate(ssd, order=order)
    xcheck.assert_bit_identical(ours, ref, [c for c in ref if c != "time"], "master", "pymaster")
    ours = xcheck.master_simulate(ssd, tmp_path / "j.csv", "-q", "--algorithm", "jacobi")
    ref = pymaster.simulate(ssd, algorithm="jacobi")
    xcheck.assert_bit_identical(ours, ref, [c for c in ref if c != "time"], "master", "pymaster")


def test_wheeled_framework_600s_bit_identical(tmp_path):
    """The paper's wheeled robot with the framework, 600 s (6000 macro steps), Gauss-Seidel in the annotated
    order: every recorded output of every component (plant, Pre, controllers, Post) is bit-identical."""
    sspf = xcheck.ssp("wheeled_framework")
    ours = xcheck.master_simulate(sspf, tmp_path / "master.csv", "--stop-time", "600", "-q")
    ref = pymaster.simulate(sspf, stop_time=600.0)
    cols = [c for c in ref if c != "time"]
    plant = [c for c in cols if c.startswith("plant.")]
    for name in ("plant.x", "plant.y", "plant.heading", "plant.goal_index", "plant.goals_reached",
                 "plant.wheel_velocity[1]", "post.yR[1]", "ctrl1.y[1]", "pre.xC[1]"):
        assert name in cols, f"pymaster does not record {name}: {cols[:30]}"
    assert len(ref["time"]) == 6001 and len(ours["time"]) == 6001
    xcheck.assert_bit_identical(ours, ref, cols, "master", "pymaster")
    # Not vacuous: the robot moves.
    xs, ys = ref["plant.x"], ref["plant.y"]
    travelled = sum(((xs[i + 1] - xs[i]) ** 2 + (ys[i + 1] - ys[i]) ** 2) ** 0.5 for i in range(len(xs) - 1))
    assert travelled > 1.0, f"the robot travelled only {travelled:.3f} m in 600 s"
    print(f"wheeled_framework 600 s: {len(cols)} columns ({len(plant)} plant) bit-identical; "
          f"path {travelled:.1f} m, goals reached {ref['plant.goals_reached'][-1]:.0f}")
