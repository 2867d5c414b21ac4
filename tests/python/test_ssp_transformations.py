"""SSP 1.0 connection transformations in three masters: the Rust master, libcosimpy 0.0.6 (libcosim) and ecospy
0.7.2 (ecos). Both other tools read `ssc:LinearTransformation` on an `ssd:Connection` (SSP 1.0 section 5.6.2:
the end connector receives factor * start + offset, defaults 1 and 0). pymaster.py does not read it, so it is
not the reference here; the values are checked against the formula and the three masters against each other.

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
    fourth Passthrough (gain 0) fed from p1 through factor and offset; Jacobi, 5 s. After every step the inputs
    are the transformed outputs of the step before (checked against the formula in the Rust master's results),
    and libcosim, ecos and the Rust master agree bit for bit.

    Why the offset sits on a connection into a gain-0 FMU: libcosim also transfers the connections once while
    the FMUs are in Initialization Mode, when a Passthrough's y still has its start 0 (it computes y on
    fmi2ExitInitializationMode). An offset would then reach the end FMU's initial output in libcosim and not
    in the Rust master (which sets inputs after initialization), a difference of the initialization sequence,
    not of the transformation: with gain 0 the end FMU's output does not depend on its input."""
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

    lc = run_libcosim(sspf, h, n, COLS)
    ec = run_ecos(sspf, h, n, COLS, tmp_path)
    # libcosim's rows are after steps 1..n; ecos's and ours start at the state after initialization. Row 0
    # of the inputs shows what the FMUs held before the first propagation, which differs between tools.
    ours_steps = {c: ours[c][1:] for c in COLS}
    ours_steps["time"] = ours["time"][1:]
    xcheck.assert_bit_identical(lc, ours_steps, COLS, "libcosim", "master")
    outs = [c for c in COLS if c.endswith(".y")]
    ins = [c for c in COLS if c.endswith(".u")]
    xcheck.assert_bit_identical(ec, ours, outs, "ecos", "master")
    # ecos transfers the connections right after each step, so its row k already holds the inputs of step
    # k + 1 (the same transformed values, one row earlier).
    ec_in = {c: ec[c][1:n] for c in ins}
    ec_in["time"] = ours["time"][2:]
    ours_in = {c: ours[c][2:] for c in ins}
    ours_in["time"] = ours["time"][2:]
    xcheck.assert_bit_identical(ec_in, ours_in, ins, "ecos", "master")
