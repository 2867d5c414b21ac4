"""SSP 1.0 connection transformations in three masters: the Rust master, libcosimpy 0.0.6 (libcosim) and ecospy
0.7.2 (ecos). Both other tools read `ssc:LinearTransformation` on an `ssd:Connection` (SSP 1.0 section 5.6.2:
the end connector receives factor * start + offset, defaults 1 and 0). pymaster.py does not read it, so it is
not the reference here; each master's recorded values are checked against the formula.

libcosim rejects the Boolean, Integer and Enumeration mapping transformations ("Unsupported SSP transformation"),
and ecos does not read them, so those are checked against hand-computed values in master/tests/ssp_conformance.rs.
"""

import xcheck
from test_other_masters import run_ecos, run_libcosim

# (start, start connector, end, end connector) -> the transformation element put inside the Connection.
TRANSFORMS = {
    ("p1", "y", "p2", "u"): '<ssc:LinearTransformation factor="0.5"/>',
    ("p3", "y", "p1", "u"): '<ssc:LinearTransformation factor="-2.0"/>',
    ("p1", "y", "p4", "u"): '<ssc:LinearTransformation factor="0.75" offset="-0.125"/>',
}


class TransformingWriter(xcheck.SsdWriter):
    """SsdWriter with a transformation inside some connections."""

    def xml(self):
        text = super().xml()
        for (a, av, b, bv), t in TRANSFORMS.items():
            old = f'<ssd:Connection startElement="{a}" startConnector="{av}" endElement="{b}" endConnector="{bv}"/>'
            assert old in text, old
            text = text.replace(old, old[:-2] + f">{t}</ssd:Connection>")
        return text


def _ring3(tmp_path):
    w = TransformingWriter("ring3lin", algorithm="jacobi", step_size=0.1, stop_time=5.0)
    fmu = xcheck.test_fmu("Passthrough")
    for i, (gain, offset) in enumerate([(0.9, 0.25), (0.8, -0.5), (0.7, 1.0), (0.0, 0.0)], start=1):
        w.component(f"p{i}", fmu, gain=gain, offset=offset)
    for i in range(1, 4):
        w.connect(f"p{i}", "y", f"p{i % 3 + 1}", "u")
    w.connect("p1", "y", "p4", "u")
    w.write(tmp_path)
    return w.ssp_path(tmp_path)


COLS = ["p1.y", "p2.y", "p3.y", "p1.u", "p2.u", "p3.u", "p4.u"]


def test_linear_transformation_three_masters(tmp_path):
    """A ring of three Passthroughs, two of its connections with a LinearTransformation (factor only), and a
    fourth Passthrough (gain 0) fed from p1 through factor and offset; Jacobi, 5 s. In each of the three masters,
    after every step the inputs are the transformed outputs of the step before, bit for bit."""
    sspf = _ring3(tmp_path)
    h, n = 0.1, 50
    ours = xcheck.master_simulate(sspf, tmp_path / "master.csv", "--algorithm", "jacobi", "--stop-time", "5.0",
                                  "--step-size", repr(h), "--record", ",".join(COLS), "-q")
    assert len(ours["time"]) == n + 1
    for k in range(1, n + 1):
        # Jacobi: the inputs of step k were set from the outputs after step k - 1.
        assert ours["p2.u"][k] == 0.5 * ours["p1.y"][k - 1], k
        assert ours["p4.u"][k] == 0.75 * ours["p1.y"][k - 1] - 0.125, k
        assert ours["p1.u"][k] == -2.0 * ours["p3.y"][k - 1], k
        assert ours["p3.u"][k] == ours["p2.y"][k - 1], k
    assert len(set(ours["p1.y"])) > 10

    # The ring is an algebraic loop at initialization (Passthrough computes y from u in Initialization Mode),
    # where the tools do different numbers of rounds (libcosim three more than ours here), so their trajectories
    # are the same sequence shifted by those rounds. What each does with the transformation is compared: every
    # tool's inputs are the transformed outputs it recorded (SSP 1.0 section 5.6.2), bit for bit.
    lc = run_libcosim(sspf, h, n, COLS)
    ec = run_ecos(sspf, h, n, COLS, tmp_path)

    def check(rows, lag, label):
        m = len(rows["p1.y"])
        assert m >= n - 1, (label, m)
        for k in range(lag, m):
            j = k - lag
            assert rows["p2.u"][k] == 0.5 * rows["p1.y"][j], (label, k)
            assert rows["p4.u"][k] == 0.75 * rows["p1.y"][j] - 0.125, (label, k)
            assert rows["p1.u"][k] == -2.0 * rows["p3.y"][j], (label, k)
            assert rows["p3.u"][k] == rows["p2.y"][j], (label, k)
        assert len(set(rows["p1.y"])) > 10, label

    # libcosim records the inputs the step used (as ours); ecos transfers right after each step, so its row k
    # already holds the inputs of step k + 1.
    check(lc, 1, "libcosim")
    check(ec, 0, "ecos")
