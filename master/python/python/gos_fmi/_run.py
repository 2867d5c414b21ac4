"""`simulate` and `System`: the Rust master in-process, with fmpy's conventions for results."""

from __future__ import annotations

import os
import pathlib
import warnings
from typing import Any, Mapping, Sequence

import numpy as np

from gos_fmi import _native

MasterError = _native.MasterError
State = _native.State

# The dtype codes `_native` gives each column: as fmpy's recorder types FMI 2.0 variables.
_DTYPES = {"d": np.float64, "i": np.int32, "?": np.bool_}


def _path(name: str, value) -> str:
    try:
        return os.fspath(value)
    except TypeError:
        raise TypeError(f"{name} must be a path (str or os.PathLike), "
                        f"not {type(value).__name__}") from None


def _number(name: str, value) -> float | None:
    """None, or the float of a real number (not a bool, not a str): a TypeError naming the argument."""
    if value is None:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a number, not {type(value).__name__}")
    return float(value)


def _opt_str(name: str, value) -> str | None:
    if value is not None and not isinstance(value, str):
        raise TypeError(f"{name} must be a str, not {type(value).__name__}")
    return value


def _text(name: str, value: Any) -> str:
    """A start value as the master's NAME=VALUE text; parsed there by the variable's type."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        x = float(value)
        # An integral float is also a valid Integer value (fmpy converts by the variable's type).
        return str(int(x)) if x.is_integer() and abs(x) < 2**53 else repr(x)
    if isinstance(value, str):
        return value
    raise TypeError(f"start_values[{name!r}] must be a float, int, bool or str, "
                    f"not {type(value).__name__}")


def _input(value):
    """fmpy's input format (a structured array, time first) or a CSV path."""
    if value is None:
        return None, None
    if isinstance(value, np.ndarray) and value.dtype.names:
        names = list(value.dtype.names)
        if len(names) < 2:
            raise ValueError("input: a structured array needs a time field and one field per input")
        times = np.asarray(value[names[0]], dtype=np.float64).tolist()
        cols = [np.asarray(value[n], dtype=np.float64).tolist() for n in names[1:]]
        return None, (names[1:], times, cols)
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value), None
    raise TypeError("input must be a structured NumPy array (fmpy's format: time first, one field "
                    f"per input) or the path of a CSV file, not {type(value).__name__}")


def _str_list(name: str, value) -> list[str] | None:
    if value is None:
        return None
    if isinstance(value, str) or not all(isinstance(v, str) for v in value):
        raise TypeError(f"{name} must be a list of variable names (str)")
    return list(value)


def _master_program() -> str | None:
    """The program that serves isolated instances: the package's `master`, else $GOS_FMI_ISOLATE_EXE."""
    packaged = pathlib.Path(__file__).parent / "data" / "bin" / "master"
    if packaged.is_file():
        return str(packaged)
    return os.environ.get("GOS_FMI_ISOLATE_EXE")


# Every instance isolated in this process (also by `System`, the console script and the automatic isolation
# of single-instance FMUs) is served by the package's master, not by the Python interpreter.
if _master_program() is not None:
    os.environ.setdefault("GOS_FMI_ISOLATE_EXE", _master_program())


def _size(name: str, value) -> int | None:
    """None, bytes, or a size text as the command line takes it ("512M", "2G")."""
    if value is None:
        return None
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool) and value > 0:
        return int(value)
    if isinstance(value, str):
        units = {"k": 1 << 10, "m": 1 << 20, "g": 1 << 30, "t": 1 << 40}
        t = value.strip()
        mult = units.get(t[-1:].lower(), 1)
        digits = t[:-1] if t[-1:].lower() in units else t
        try:
            n = float(digits) * mult
        except ValueError:
            n = 0
        if n > 0:
            return int(n)
    raise ValueError(f"{name} must be a positive number of bytes or a size like '512M', not {value!r}")


def _isolation(isolate, memory) -> dict:
    """The native arguments of `isolate` and `isolate_memory`."""
    if isolate is None or isolate is False:
        text = None
    elif isolate is True:
        text = "all"
    elif isinstance(isolate, str):
        text = isolate
    elif all(isinstance(c, str) for c in isolate):
        text = ",".join(isolate)
    else:
        raise TypeError("isolate must be 'all', 'none', 'off', True or a list of component names")
    isolating = text not in (None, "none", "off") or memory is not None
    exe = _master_program()
    if isolating and exe is None:
        raise MasterError("isolate: no master program to run the isolated instances in (the package's "
                          "data/bin/master is missing): set GOS_FMI_ISOLATE_EXE to one")
    return {"isolate": text, "isolate_memory": _size("isolate_memory", memory), "isolate_exe": exe}


def _replace(value: Mapping | None) -> list[tuple[str, str]]:
    if not value:
        return []
    if not isinstance(value, Mapping):
        raise TypeError("replace must be a dict {component: 'Other.fmu'}")
    return [(str(c), _path(f"replace[{c!r}]", f)) for c, f in value.items()]


def simulate(filename, start_time: float | None = None, stop_time: float | None = None,
             step_size: float | None = None, output_interval: float | None = None,
             start_values: Mapping[str, Any] | None = None, input=None,
             output: Sequence[str] | None = None, algorithm: str | None = None,
             tolerance: float | None = None, replace: Mapping[str, Any] | None = None,
             timeout: float | None = None, order: Sequence[str] | None = None,
             quiet: bool = False, isolate=None, isolate_memory=None) -> np.ndarray:
    """Simulates an FMU (``.fmu``) or an SSP system (``.ssp``, ``.ssd``) in the Rust master, as
    ``master simulate`` does, and returns what ``fmpy.simulate_fmu`` returns: a structured NumPy
    array, ``time`` first, one field per recorded variable (Real float64, Integer and
    Enumeration int32, Boolean bool; for a single FMU in fmpy's order: Reals, Integers, Booleans).

    start_time, stop_time, step_size: default from the DefaultExperiment (or the SSD).
    output_interval: record only every multiple of this (a multiple of the step size).
    start_values: {name: value} set before initialization (``component.variable`` in a system).
    input: fmpy's input format (structured array, time first) or a CSV path; Real inputs are
        interpolated linearly, Integer and Boolean held.
    output: the variables to record (default: every output).
    algorithm: ``"jacobi"`` or ``"gauss-seidel"`` (default: the SSD's, else jacobi); order: the
        Gauss-Seidel order.  tolerance: relative tolerance for fmi2SetupExperiment.
    replace: {component: other.fmu} for the components of a system.
    timeout: seconds of wall time; then the run stops and what was computed is returned (with a
        RuntimeWarning), as fmpy does.
    isolate: run instances in child processes (the package's ``master`` program), as
        ``--isolate``: ``"all"`` (or True), ``"none"`` (default: only the automatic isolation of
        FMUs declaring canBeInstantiatedOnlyOncePerProcess), ``"off"``, or a list of component
        names. A crash of an isolated FMU raises ``MasterError`` whose ``result`` holds the rows
        before it; one that hangs is killed by ``timeout``.
    isolate_memory: the most data memory each child may use: bytes (int) or a size ("512M").
    Errors of the master raise ``MasterError`` with the one-line message of the command line.
    """
    starts = start_values or {}
    if not isinstance(starts, Mapping):
        raise TypeError("start_values must be a dict {name: value}")
    csv, table = _input(input)
    columns, dtypes, data, ended, crashed = _native.simulate(
        _path("filename", filename), start_time=_number("start_time", start_time),
        stop_time=_number("stop_time", stop_time), step_size=_number("step_size", step_size),
        output_interval=_number("output_interval", output_interval),
        start_values=[f"{n}={_text(n, v)}" for n, v in starts.items()],
        input_csv=csv, input_table=table, output=_str_list("output", output),
        algorithm=_opt_str("algorithm", algorithm), order=_str_list("order", order),
        tolerance=_number("tolerance", tolerance),
        replace=_replace(replace), timeout=_number("timeout", timeout), quiet=bool(quiet),
        **_isolation(isolate, isolate_memory))
    if ended is not None:
        warnings.warn(ended, RuntimeWarning, stacklevel=2)
    flat = np.frombuffer(data, dtype="<f8").reshape(-1, 1 + len(columns))
    result = np.empty(len(flat), dtype=[("time", np.float64)]
                      + [(c, _DTYPES[d]) for c, d in zip(columns, dtypes)])
    result["time"] = flat[:, 0]
    for i, c in enumerate(columns):
        result[c] = flat[:, 1 + i]
    if crashed is not None:
        e = MasterError(crashed)
        e.result = result
        raise e
    return result


class System:
    """An FMU or a system stepped from Python::

        with gos_fmi.System(gos_fmi.ssp("wheeled_framework"), step_size=0.05) as sys:
            sys.set("plant.defect_wheel", 2)       # before initialization: a start value
            while sys.time < 10:
                sys.step()
            x = sys.get_values(["plant.x", "plant.y"])

    Values set before the first ``step`` (or ``initialize()``) are start values and parameters;
    after it they go to the running instances. ``save_state()`` / ``restore_state(s)`` save and
    restore every instance. ``close()`` (or leaving the ``with`` block) frees the instances and
    removes the unpacked files.
    """

    def __init__(self, filename, *, start_time: float | None = None,
                 stop_time: float | None = None, step_size: float | None = None,
                 algorithm: str | None = None, tolerance: float | None = None,
                 replace: Mapping[str, Any] | None = None,
                 start_values: Mapping[str, Any] | None = None):
        if start_values is not None and not isinstance(start_values, Mapping):
            raise TypeError("start_values must be a dict {name: value}")
        self._sys = _native.System(
            _path("filename", filename), start_time=_number("start_time", start_time),
            stop_time=_number("stop_time", stop_time), step_size=_number("step_size", step_size),
            algorithm=_opt_str("algorithm", algorithm), tolerance=_number("tolerance", tolerance),
            replace=_replace(replace), start_values=dict(start_values or {}))
        # The native methods themselves: no Python frame between the caller and the master.
        self.set = self._sys.set
        self.get = self._sys.get
        self.step = self._sys.step
        self.advance_to = self._sys.advance_to
        self.initialize = self._sys.initialize
        self.save_state = self._sys.save_state
        self.restore_state = self._sys.restore_state
        self.close = self._sys.close

    def set_values(self, values: Mapping[str, Any]) -> None:
        """Sets several variables by name (see ``set``)."""
        for name, value in values.items():
            self._sys.set(name, value)

    def get_values(self, names: Sequence[str]) -> np.ndarray:
        """The values of ``names`` as a float64 array (Integer and Boolean as numbers)."""
        return np.frombuffer(self._sys.get_reals(_str_list("names", names)), dtype="<f8").copy()

    time = property(lambda self: self._sys.time, doc="The simulation time.")
    steps = property(lambda self: self._sys.steps, doc="The macro steps done.")
    step_size = property(lambda self: self._sys.step_size, doc="The macro step size.")
    stop_time = property(lambda self: self._sys.stop_time, doc="The experiment's stop time.")
    components = property(lambda self: self._sys.components, doc="The component names.")
    closed = property(lambda self: self._sys.closed, doc="True once closed.")

    def __enter__(self) -> "System":
        return self

    def __exit__(self, *exc) -> None:
        self._sys.close()
