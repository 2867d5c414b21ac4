"""FMI 3.0's 64-bit integers (and UInt32 above 2^31) through the master, over their whole range: set as start
values, got, recorded in the CSV as exact text (never through float64, which is exact only up to 2^53),
connected in systems element by element (Int64 to Int64 exactly; FMI 2.0 Integer to and from FMI 3.0 Int64
where the value fits, an error naming the variable at the step where it does not), and carried through
`--isolate`. The C test FMU AllTypes3 (tests/test_fmu3_c) at its extremes; fmpy 0.3.32 is the referee.

FMI 3.0 section 2.2.6.2 (fmi3GetInt64/fmi3SetUInt64...: the C types int64_t, uint64_t); FMI 2.0 section
2.2.6.2 (fmi2Integer is a C int: 32 bits)."""

from __future__ import annotations

import csv

import numpy as np
from fmpy import simulate_fmu

import xcheck

INTEGER_TYPES = ("Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64")
# The extremes of the wide types (AllTypes3's own defaults: u_Int64 = -9223372036854775000,
# p_UInt64 = 2^63 + 1, p_UInt32 = 4000000000, are kept).
EXTREMES = {"u_UInt64": 2**64 - 1, "p_Int64": -(2**63), "u_UInt32": 2**32 - 1}
M64 = 2**64


def _start_args(values):
    return [a for k, v in values.items() for a in ("--start-value", f"{k}={v}")]


def _text_rows(path):
    """The CSV as {column: [text, ...]}: the master's integers compared as written, not as floats."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {h: [r[j] for r in rows[1:]] for j, h in enumerate(rows[0])}


def test_extremes_are_recorded_exactly_as_fmpy(tmp_path):
    """Every integer output of AllTypes3 equals fmpy's at every step, digit for digit, with the 64-bit inputs at
    the ends of their ranges; fmpy's columns have their FMI 3.0 types (int64, uint64, uint32), and the
    values are those of the model's formula y = u + p*n in 64-bit wrap-around arithmetic."""
    fmu = xcheck.test_fmu3("AllTypes3")
    xcheck.run_master(["simulate", fmu, "-o", tmp_path / "a.csv", "-q", *_start_args(EXTREMES)])
    ours = _text_rows(tmp_path / "a.csv")
    theirs = simulate_fmu(str(fmu), start_values=EXTREMES)
    assert theirs["y_Int64"].dtype == np.int64 and theirs["y_UInt64"].dtype == np.uint64
    assert theirs["y_UInt32"].dtype == np.uint32
    assert len(ours["time"]) == len(theirs) == 11
    for t in INTEGER_TYPES:
        c = f"y_{t}"
        assert ours[c] == [str(int(x)) for x in theirs[c]], (c, ours[c], list(theirs[c]))
    for n in range(11):
        assert int(ours["y_Int64"][n]) == (-9223372036854775000 - 2**63 * n + 2**63) % M64 - 2**63
        assert int(ours["y_UInt64"][n]) == (M64 - 1 + (2**63 + 1) * n) % M64
        assert int(ours["y_UInt32"][n]) == (2**32 - 1 + 4000000000 * n) % 2**32
    # Values that float64 cannot hold: f64 would have rounded them to an even neighbour.
    assert ours["y_UInt64"][0] == "18446744073709551615" and ours["y_Int64"][0] == "-9223372036854775000"


def test_isolated_instance_carries_the_64_bit_values(tmp_path):
    """--isolate all: the child process passes every integer whole (16 bytes a value): the same CSV bytes."""
    fmu = xcheck.test_fmu3("AllTypes3")
    args = [*_start_args(EXTREMES), "-q"]
    xcheck.run_master(["simulate", fmu, "-o", tmp_path / "in.csv", *args])
    xcheck.run_master(["simulate", fmu, "-o", tmp_path / "iso.csv", "--isolate", "all", *args])
    assert (tmp_path / "in.csv").read_bytes() == (tmp_path / "iso.csv").read_bytes()
    assert "18446744073709551615" in (tmp_path / "iso.csv").read_text()


def test_a_value_outside_its_type_is_one_error_naming_it(tmp_path):
    """Beyond UInt64 or below Int64, and a negative UInt32: refused, never wrapped."""
    fmu = xcheck.test_fmu3("AllTypes3")
    for name, value, ty in (("u_UInt64", 2**64, "UInt64"), ("u_Int64", -(2**63) - 1, "Int64"),
                            ("u_UInt32", -1, "UInt32")):
        p = xcheck.run_master(["simulate", fmu, "-o", tmp_path / "a.csv", *_start_args({name: value})],
                              check=False)
        line = xcheck.one_error_line(p)
        assert line.endswith(f"AllTypes3: {value} does not fit the {ty} variable {name} at t = 0"), line


def _system(tmp_path, name, components, connections, stop_time=1.0):
    w = xcheck.SsdWriter(name, algorithm="gauss-seidel", step_size=0.1, stop_time=stop_time)
    for comp, path, params in components:
        w.component(comp, path, **params)
    for c in connections:
        w.connect(*c)
    w.write(tmp_path / name)
    return w.ssp_path(tmp_path / name)


def test_int64_uint64_uint32_connections_are_exact(tmp_path):
    """Two AllTypes3 in Gauss-Seidel order a, b: a's y_Int64, y_UInt64 and y_UInt32 feed b's inputs, so b's
    outputs are a's plus b's p*n, to the last digit, at every step; in process and isolated alike."""
    fmu = xcheck.test_fmu3("AllTypes3")
    ssp = _system(tmp_path, "wide", [("a", fmu, {"u_UInt64": 2**64 - 1, "p_Int64": -(2**63)}),
                                     ("b", fmu, {"p_Int64": 2**62 + 3, "p_UInt64": 2**64 - 7})],
                  [("a", f"y_{t}", "b", f"u_{t}") for t in ("Int64", "UInt64", "UInt32")])
    rec = ["--record", "a.y_Int64,a.y_UInt64,a.y_UInt32,b.y_Int64,b.y_UInt64,b.y_UInt32", "-q"]
    xcheck.run_master(["simulate", ssp, "-o", tmp_path / "in.csv", *rec])
    xcheck.run_master(["simulate", ssp, "-o", tmp_path / "iso.csv", "--isolate", "all", *rec])
    assert (tmp_path / "in.csv").read_bytes() == (tmp_path / "iso.csv").read_bytes()
    r = _text_rows(tmp_path / "in.csv")
    assert len(r["time"]) == 11
    wrap_i64 = lambda x: (x + 2**63) % M64 - 2**63  # noqa: E731
    for n in range(11):
        a_i, a_u, a_u32 = (int(r[f"a.y_{t}"][n]) for t in ("Int64", "UInt64", "UInt32"))
        assert a_i == wrap_i64(-9223372036854775000 - 2**63 * n)
        assert a_u == (M64 - 1 + (2**63 + 1) * n) % M64
        assert int(r["b.y_Int64"][n]) == wrap_i64(a_i + (2**62 + 3) * n)
        assert int(r["b.y_UInt64"][n]) == (a_u + (M64 - 7) * n) % M64
        assert int(r["b.y_UInt32"][n]) == (a_u32 + 4000000000 * n) % 2**32


def test_fmi2_integer_and_fmi3_int64_connect_where_the_value_fits(tmp_path):
    """FMI 2.0 Passthrough's Integer output `steps` feeds AllTypes3's UInt64 input, and AllTypes3's y_Int64
    (-2 + n) feeds Passthrough's Integer input k: both cross exactly (k_out is k of the last step)."""
    p2 = xcheck.test_fmu("Passthrough")
    fmu = xcheck.test_fmu3("AllTypes3")
    ssp = _system(tmp_path, "mixed", [("p", p2, {}), ("a", fmu, {"u_Int64": -2, "p_Int64": 1})],
                  [("p", "steps", "a", "u_UInt64"), ("a", "y_Int64", "p", "k")], stop_time=0.5)
    xcheck.run_master(["simulate", ssp, "-o", tmp_path / "m.csv", "-q", "--record",
                       "p.steps,p.k_out,a.y_Int64,a.y_UInt64"])
    r = _text_rows(tmp_path / "m.csv")
    assert len(r["time"]) == 6
    for n in range(6):
        steps = int(r["p.steps"][n])
        assert steps == n
        # a steps after p in the order: its UInt64 input is p's count of this step.
        assert int(r["a.y_UInt64"][n]) == (steps + (2**63 + 1) * n) % M64
    assert [int(x) for x in r["a.y_Int64"]] == [-2 + n for n in range(6)]
    # p steps first, so its k is a's output of the step before: k_out after step n is a's y_Int64 after n - 1.
    assert [int(x) for x in r["p.k_out"]][1:] == [-2 + n for n in range(5)], r["p.k_out"]


def test_an_int64_that_does_not_fit_an_fmi2_integer_is_an_error_at_its_step(tmp_path):
    """y_Int64 = 2^31 * n: 0 fits Passthrough's 32-bit k, 2^31 after the first step does not. p steps first, so
    it receives that value for its step from t = 0.1: the run stops there with one error naming the instance,
    the variable and the value (no wrap to -2^31), and the rows before it."""
    p2 = xcheck.test_fmu("Passthrough")
    fmu = xcheck.test_fmu3("AllTypes3")
    ssp = _system(tmp_path, "narrow", [("p", p2, {}), ("a", fmu, {"u_Int64": 0, "p_Int64": 2**31})],
                  [("a", "y_Int64", "p", "k")])
    p = xcheck.run_master(["simulate", ssp, "-o", tmp_path / "n.csv", "--record", "a.y_Int64,p.k_out"],
                          check=False)
    line = xcheck.one_error_line(p)
    assert line.endswith("p: 2147483648 does not fit the 32-bit FMI 2.0 Integer variable k at t = 0.1"), line
    assert _text_rows(tmp_path / "n.csv")["a.y_Int64"] == ["0", "2147483648"]


def test_an_input_file_sets_64_bit_integers_exactly(tmp_path):
    """`--input FILE.csv` with Int64 and UInt64 columns beyond 2^53 (2^62 + 1, UInt64's largest: float64 would
    round both): each cell is read as the integer it spells, so the outputs equal the formula y = u + p*n and
    fmpy's run with the same table as int64/uint64 columns, digit for digit. FMI 3.0 section 2.2.6.2
    (fmi3SetInt64/fmi3SetUInt64 take int64_t/uint64_t)."""
    import numpy as np

    fmu = xcheck.test_fmu3("AllTypes3")
    big = 2**62 + 1
    (tmp_path / "in.csv").write_text(f"time,u_Int64,u_UInt64\n0,{big},{M64 - 1}\n0.5,{-big},{2**63 + 1}\n")
    starts = {"p_Int64": 3, "p_UInt64": 0}
    xcheck.run_master(["simulate", fmu, "-o", tmp_path / "a.csv", "-q", "--input", tmp_path / "in.csv",
                       *_start_args(starts)])
    ours = _text_rows(tmp_path / "a.csv")
    signals = np.array([(0.0, big, M64 - 1), (0.5, -big, 2**63 + 1)],
                       dtype=[("time", np.float64), ("u_Int64", np.int64), ("u_UInt64", np.uint64)])
    theirs = simulate_fmu(str(fmu), input=signals, start_values=starts)
    for c in ("y_Int64", "y_UInt64"):
        assert ours[c] == [str(int(x)) for x in theirs[c]], (c, ours[c], list(theirs[c]))
    # The row at t = 0.1 n holds the input of the step before it: the row at 0.5 applies from t = 0.5 on.
    assert ours["y_Int64"] == [str(big + 3 * n if n <= 5 else -big + 3 * n) for n in range(11)]
    assert ours["y_UInt64"] == [str(M64 - 1)] * 6 + [str(2**63 + 1)] * 5
    # A cell that is not an integer, for an Integer input: one line naming file, row and column.
    (tmp_path / "bad.csv").write_text("time,u_Int64\n0,1\n1,1.5\n")
    p = xcheck.run_master(["simulate", fmu, "-o", tmp_path / "b.csv", "--input", tmp_path / "bad.csv"],
                          check=False)
    line = xcheck.one_error_line(p)
    assert "bad.csv: row 1, column 2 (u_Int64): row 3: not an Integer" in line, line
