"""`simulate` and `System`: the Rust master in-process, with fmpy's conventions for results."""

from __future__ import annotations

import json
import logging
import math
import os
import pathlib
import re
import warnings
import zipfile
from typing import Any, Mapping, Sequence

import numpy as np

from gos_fmi import _native

MasterError = _native.MasterError
State = _native.State

# The dtype codes `_native` gives each column: as fmpy's recorder types the variables (FMI 3.0
# integers in their own width: Int64 and UInt64 exactly).
_DTYPES = {"f": np.float32, "d": np.float64, "i": np.int32, "?": np.bool_, "i1": np.int8, "u1": np.uint8,
           "i2": np.int16, "u2": np.uint16, "u4": np.uint32, "i8": np.int64, "u8": np.uint64}


def _path(name: str, value) -> str:
    try:
        return os.fspath(value)
    except TypeError:
        raise TypeError(f"{name} must be a path (str or os.PathLike), "
                        f"not {type(value).__name__}") from None


def _number(name: str, value) -> float | None:
    """None, or the float of a finite real number (not a bool, not a str): a TypeError or ValueError
    naming the argument."""
    if value is None:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a number, not {type(value).__name__}")
    if not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, not {value}")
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


def _input_column(col):
    """One input column as the native side takes it: ints for an integer or bool column, exactly
    (float64 holds integers only up to 2**53: an int64 or uint64 input beyond it would lose
    digits), floats otherwise."""
    kind = col.dtype.kind
    if kind == "b":
        return col.astype(np.int64).tolist()
    if kind in "iu":
        return col.tolist()
    return np.asarray(col, dtype=np.float64).tolist()


def _input(value):
    """fmpy's input format (a structured array, time first) or a CSV path."""
    if value is None:
        return None, None
    if isinstance(value, np.ndarray) and value.dtype.names:
        names = list(value.dtype.names)
        if len(names) < 2:
            raise ValueError("input: a structured array needs a time field and one field per input")
        times = np.asarray(value[names[0]], dtype=np.float64).tolist()
        # Integer (and bool) columns go as Python ints, exactly: float64 holds integers only
        # up to 2**53 (an int64 or uint64 input beyond it would lose digits).
        cols = [_input_column(value[n]) for n in names[1:]]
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


def _size(name: str, value) -> int | None:
    """None, bytes, or a size text as the command line takes it ("512M", "2G"; parsed by the master)."""
    if value is None:
        return None
    if isinstance(value, (int, np.integer)) and not isinstance(value, bool) and value > 0:
        return int(value)
    if isinstance(value, str):
        try:
            return _native.parse_size(value)
        except ValueError as e:
            raise ValueError(f"{name}: {e}") from None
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
    spin = os.environ.get("GOS_FMI_ISOLATE_SPIN_US")
    try:
        spin_us = None if spin in (None, "") else int(spin)
    except ValueError:
        raise ValueError(f"GOS_FMI_ISOLATE_SPIN_US must be a whole number of microseconds, not {spin!r}") from None
    # The executable and the spin as the `master` program takes them from its environment.
    return {"isolate": text, "isolate_memory": _size("isolate_memory", memory), "isolate_exe": exe,
            "isolate_spin_us": spin_us}


def _replace(value: Mapping | None) -> list[tuple[str, str]]:
    if not value:
        return []
    if not isinstance(value, Mapping):
        raise TypeError("replace must be a dict {component: 'Other.fmu'}")
    return [f"{c}={_path(f'replace[{c!r}]', f)}" for c, f in value.items()]


# fmpy.simulate_fmu's keywords for what this master does not do (FMI call plumbing,
# instances made elsewhere): given, they are a TypeError naming them, never ignored.
_FMPY_NOT_HERE = ("visible", "fmi_call_logger", "model_description", "fmu_instance",
                  "set_input_derivatives", "remote_platform", "early_return_allowed", "use_event_mode",
                  "initialize", "terminate", "fmu_state", "set_stop_time")

# fmi2Status by name, for fmpy's logger(component, instance, status, category, message).
_STATUS = {"OK": 0, "Warning": 1, "Discard": 2, "Error": 3, "Fatal": 4, "Pending": 5}
# The line the master logs for an FMU's message: `[instance] fmi2Warning category: text`.
_LOG_LINE = re.compile(r"^\[(?P<instance>.*?)\] (?:fmi[23])?(?P<status>[A-Za-z]+) (?P<category>\S*): (?P<message>.*)$",
                       re.S)


def _refuse_fmpy_only(extra: Mapping[str, Any], where: str) -> None:
    if not extra:
        return
    names = ", ".join(sorted(extra))
    known = [n for n in extra if n in _FMPY_NOT_HERE]
    why = (" (fmpy.simulate_fmu's, for what this master does not do: FMI call logging, instances made "
           "elsewhere)") if known else ""
    raise TypeError(f"{where} got unexpected keyword argument(s) {names}{why}")


def _options(filename, *, start_time, stop_time, step_size, output_interval, relative_tolerance,
             fmi_type, solver, start_values, input, output, algorithm, order, replace, quiet, debug_logging,
             isolate, isolate_memory, unpack_limit, timeout=None,
             record_events=False) -> tuple[str, str, tuple | None]:
    """The path, the native options (JSON) and the input table of a run, checked once for
    `simulate` and `System` alike."""
    path = _path("filename", filename)
    if fmi_type not in (None, "CoSimulation", "ModelExchange"):
        raise ValueError(f"fmi_type must be 'CoSimulation' or 'ModelExchange', not {fmi_type!r}")
    if solver not in (None, "CVode", "Euler"):
        raise ValueError(f"solver must be 'CVode' or 'Euler', not {solver!r}")
    starts = start_values or {}
    if not isinstance(starts, Mapping):
        raise TypeError("start_values must be a dict {name: value}")
    step = _number("step_size", step_size)
    interval = _number("output_interval", output_interval)
    if fmi_type == "ModelExchange" or (fmi_type is None and _model_exchange_only(path)):
        # fmpy's meaning for Model Exchange: the solver steps (Euler) and the results are recorded at the
        # output interval, by default the step size, doubled while there would be more than 1000 points.
        step, interval = _fmpy_me_interval(path, _number("start_time", start_time),
                                           _number("stop_time", stop_time), step, interval), None
    elif step is None and interval is not None:
        # fmpy's meaning for Co-Simulation: the output interval is the communication step.
        step, interval = interval, None
    if step is None and not path.lower().endswith((".ssp", ".ssd")):
        step = _fmpy_default_step(path, _number("start_time", start_time), _number("stop_time", stop_time))
    csv, table = _input(input)
    options = dict(
        start_time=_number("start_time", start_time), stop_time=_number("stop_time", stop_time),
        step_size=step, output_interval=interval,
        start_values=[f"{n}={_text(n, v)}" for n, v in starts.items()],
        input=csv, record=_str_list("output", output),
        algorithm=_opt_str("algorithm", algorithm), order=_str_list("order", order),
        relative_tolerance=_number("relative_tolerance", relative_tolerance),
        fmi_type=fmi_type, solver=solver, record_events=bool(record_events), replace=_replace(replace),
        quiet=bool(quiet), verbose=bool(debug_logging) and not quiet,
        unpack_limit=_size("unpack_limit", unpack_limit), timeout=_number("timeout", timeout),
        isolate=_isolation(isolate, isolate_memory))
    # The master's own options type reads them (`RunArgs`, the command line's names); floats
    # cross as their shortest repr, which the master parses back to the same bits.
    return path, json.dumps(options, allow_nan=False), table


def _fmpy_default_step(path: str, start: float | None, stop: float | None) -> float | None:
    """fmpy's communication step of an FMU run without step_size and output_interval: the
    DefaultExperiment's stepSize, doubled while the run would have more than 1000 steps."""
    t0, t1, h = _native.default_experiment(path)
    start = start if start is not None else (t0 if t0 is not None else 0.0)
    stop = stop if stop is not None else (t1 if t1 is not None else start + 1.0)
    if h is None:
        return None
    while (stop - start) / h > 1000:
        h *= 2
    return h


def _model_exchange_only(path: str) -> bool:
    """An FMU (archive or folder) whose model description has <ModelExchange> and no <CoSimulation>: the
    master runs it as Model Exchange, so fmpy's Model Exchange defaults apply."""
    if path.lower().endswith((".ssp", ".ssd")):
        return False
    try:
        if os.path.isdir(path):
            xml = pathlib.Path(path, "modelDescription.xml").read_bytes()
        else:
            with zipfile.ZipFile(path) as z:
                xml = z.read("modelDescription.xml")
    except (OSError, KeyError, zipfile.BadZipFile):
        return False
    return b"<ModelExchange" in xml and b"<CoSimulation" not in xml


def _fmpy_me_interval(path: str, start: float | None, stop: float | None, step: float | None,
                      interval: float | None) -> float:
    """fmpy's output interval of a Model Exchange run (fmpy.simulation.simulate_fmu and simulateME)."""
    t0, t1, _ = _native.default_experiment(path)
    start = start if start is not None else (t0 if t0 is not None else 0.0)
    stop = stop if stop is not None else (t1 if t1 is not None else start + 1.0)
    if interval is not None:
        return interval
    if step is None:
        step = 10 ** (round(math.log10(stop - start)) - 3)
    interval = step
    while (stop - start) / interval > 1000:
        interval *= 2
    return interval


def _check_description(path: str, validate: bool) -> None:
    """fmpy's `validate=True`: an FMU whose model description has problems is not run."""
    if validate and not path.lower().endswith((".ssp", ".ssd")):
        problems = _native.validate_model_description(path)
        if problems:
            raise MasterError(f"{path}: the model description is not valid ({len(problems)} problem"
                              f"{'s' if len(problems) > 1 else ''}): " + "; ".join(problems))


class StepRecorder:
    """What fmpy's ``step_finished(time, recorder)`` receives as ``recorder``: the rows recorded
    so far (``rows``, tuples with the time first) and ``result()``, the structured array of them."""

    def __init__(self, step_finished):
        self._step_finished = step_finished
        self.rows: list[tuple] = []
        self._dtype = None

    def start(self, columns, dtypes):
        self._dtype = [("time", np.float64)] + [(c, _DTYPES[d]) for c, d in zip(columns, dtypes)]

    def row(self, time, values) -> bool:
        self.rows.append((time, *values))
        # fmpy calls step_finished after each step, not for the row at the start time.
        return len(self.rows) == 1 or bool(self._step_finished(time, self))

    def result(self) -> np.ndarray:
        return np.array(self.rows, dtype=self._dtype)


class _FmuLogger(logging.Handler):
    """Hands each line an FMU logs during one run to fmpy's `logger` callback."""

    def __init__(self, callback):
        super().__init__(logging.DEBUG)
        self.callback = callback

    def emit(self, record):
        m = _LOG_LINE.match(record.getMessage())
        if m:
            self.callback(None, m["instance"].encode(), _STATUS.get(m["status"], 0), m["category"].encode(),
                          m["message"].encode())


def simulate(filename, validate: bool = True, start_time: float | None = None,
             stop_time: float | None = None, *, step_size: float | None = None,
             relative_tolerance: float | None = None, output_interval: float | None = None,
             record_events: bool = True, fmi_type: str | None = None, solver: str | None = None,
             start_values: Mapping[str, Any] | None = None, apply_default_start_values: bool = False,
             input=None, output: Sequence[str] | None = None, timeout: float | None = None,
             debug_logging: bool = False, logger=None, step_finished=None,
             algorithm: str | None = None, order: Sequence[str] | None = None,
             replace: Mapping[str, Any] | None = None, quiet: bool = False, isolate=None,
             isolate_memory=None, unpack_limit=None, **fmpy_only) -> np.ndarray:
    """Simulates an FMU (``.fmu``) or an SSP system (``.ssp``, ``.ssd``) in the Rust master, as
    ``master simulate`` does, and returns what ``fmpy.simulate_fmu`` returns: a structured NumPy
    array, ``time`` first, one field per recorded variable (Real float64, Integer and
    Enumeration int32, Boolean bool; for a single FMU in fmpy's order: Reals, Integers, Booleans).

    The arguments up to ``step_finished`` are ``fmpy.simulate_fmu``'s, with its meaning for a
    Co-Simulation FMU (the first four also in its positions, the others by keyword only):

    validate: check the FMU's model description first (an invalid one raises ``MasterError``).
    start_time, stop_time: default from the DefaultExperiment (or the SSD).
    step_size: the communication step (default: ``output_interval``, else the
        DefaultExperiment's or the SSD's step).
    relative_tolerance: the tolerance of every FMU's fmi2SetupExperiment (default: the FMU's).
    output_interval: without ``step_size``, the communication step (as in fmpy); with it, record
        only every multiple of this (a multiple of the step size).
    record_events: Model Exchange: also a row just before and just after each event, at its time, as
        fmpy (no effect on a Co-Simulation run or a system, whose rows are its communication points).
    fmi_type: ``None`` (Co-Simulation if the FMU has it, else Model Exchange), ``"CoSimulation"`` or
        ``"ModelExchange"`` (integrated by the master; then step_size and output_interval mean what they mean to
        fmpy: the solver's step and the points recorded are the output interval, default the step size).
    solver: Model Exchange: ``"CVode"`` (default: the variable-step BDF of the diffsol crate, with
        relative_tolerance, default 1e-5) or ``"Euler"`` (fmpy's fixed-step Euler, its rows bit for bit).
    start_values: {name: value} set before initialization (``component.variable`` in a system),
        converted by the variable's type as fmpy does (``"0.3"`` for a Real is 0.3).
    apply_default_start_values: no effect: the FMUs apply their own start values (fmpy
        deprecates it).
    input: fmpy's input format (structured array, time first) or a CSV path; Real inputs are
        interpolated linearly, Integer and Boolean held.
    output: the variables to record (default: every output).
    timeout: seconds of wall time; then the run stops and what was computed is returned (with a
        RuntimeWarning), as fmpy does.
    debug_logging: the FMUs' debug logging on, every message forwarded (logger ``gos_fmi.fmu``).
    logger: ``logger(component, instance, status, category, message)`` for each message an FMU
        logs during the run (fmpy's signature; bytes as fmpy passes them).
    step_finished: ``step_finished(time, recorder)`` after each recorded step (``recorder`` is a
        :class:`StepRecorder`); returning False ends the run there, as in fmpy.

    The others are the master's: algorithm ``"jacobi"`` or ``"gauss-seidel"`` (default: the
    SSD's, else jacobi) and order, the Gauss-Seidel order; replace: {component: other.fmu} for the
    components of a system; quiet: forward no FMU message; isolate: run instances in child
    processes (the package's ``master`` program), as ``--isolate``: ``"all"`` (or True),
    ``"none"`` (default: only the automatic isolation of FMUs declaring
    canBeInstantiatedOnlyOncePerProcess), ``"off"``, or a list of component names; a crash of an
    isolated FMU raises ``MasterError`` whose ``result`` holds the rows before it, one that hangs
    is killed by ``timeout``; isolate_memory: the most data memory each child may use, bytes or a
    size ("512M"); unpack_limit: the most bytes unpacking one archive may write (default 1G).
    Errors of the master raise ``MasterError`` with the one-line message of the command line.
    """
    _refuse_fmpy_only(fmpy_only, "simulate()")
    if not isinstance(record_events, bool) or not isinstance(apply_default_start_values, bool):
        raise TypeError("record_events and apply_default_start_values must be bools")
    if step_finished is not None and not callable(step_finished):
        raise TypeError("step_finished must be a callable step_finished(time, recorder) -> bool")
    if logger is not None and not callable(logger):
        raise TypeError("logger must be a callable logger(component, instance, status, category, message)")
    path, opts, table = _options(filename, start_time=start_time, stop_time=stop_time, step_size=step_size,
                          output_interval=output_interval, relative_tolerance=relative_tolerance,
                          fmi_type=fmi_type, solver=solver, start_values=start_values, input=input,
                          output=output,
                          algorithm=algorithm, order=order, replace=replace, quiet=quiet,
                          debug_logging=debug_logging, isolate=isolate, isolate_memory=isolate_memory,
                          unpack_limit=unpack_limit, timeout=timeout, record_events=record_events)
    _check_description(path, validate)
    hook = None if step_finished is None else StepRecorder(step_finished)
    handler = None if logger is None else _FmuLogger(logger)
    fmu_log = logging.getLogger("gos_fmi.fmu")
    level = fmu_log.level
    if handler is not None:
        # Every message reaches the callback (as fmpy's logger gets them), not only warnings.
        fmu_log.addHandler(handler)
        fmu_log.setLevel(logging.DEBUG)
    try:
        columns, dtypes, data, ended, crashed = _native.simulate(
            path, opts, table, step_hook=hook)
    finally:
        if handler is not None:
            fmu_log.removeHandler(handler)
            fmu_log.setLevel(level)
    if ended is not None:
        warnings.warn(ended, RuntimeWarning, stacklevel=2)
    # The rows come packed in the result's own (little-endian) layout: integers never pass
    # through float64.
    layout = np.dtype([("time", "<f8")] + [(c, np.dtype(_DTYPES[d]).newbyteorder("<"))
                                           for c, d in zip(columns, dtypes)])
    result = np.frombuffer(data, dtype=layout).astype(
        [("time", np.float64)] + [(c, _DTYPES[d]) for c, d in zip(columns, dtypes)])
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
                 relative_tolerance: float | None = None, output_interval: float | None = None,
                 fmi_type: str | None = None, solver: str | None = None,
                 start_values: Mapping[str, Any] | None = None, input=None, algorithm: str | None = None, order: Sequence[str] | None = None,
                 replace: Mapping[str, Any] | None = None, validate: bool = True,
                 quiet: bool = False, debug_logging: bool = False, isolate=None,
                 isolate_memory=None, unpack_limit=None, **others):
        """The arguments are those of :func:`simulate` (with its meaning; ``input`` is set before
        every step), except what only a whole run has (``output``, ``timeout``,
        ``step_finished``, ``logger``)."""
        _refuse_fmpy_only(others, "System()")
        path, opts, table = _options(filename, start_time=start_time, stop_time=stop_time,
                              step_size=step_size, output_interval=output_interval,
                              relative_tolerance=relative_tolerance, fmi_type=fmi_type, solver=solver,
                              start_values=start_values, input=input, output=None, algorithm=algorithm,
                              order=order, replace=replace, quiet=quiet, debug_logging=debug_logging,
                              isolate=isolate, isolate_memory=isolate_memory, unpack_limit=unpack_limit)
        _check_description(path, validate)
        self._sys = _native.System(path, opts, table)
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
        """The values of ``names``: a float64 array when every one is a Real (Float32 and Float64
        included), else an object array of the values as ``get`` gives them (int, bool, float),
        so that a 64-bit integer comes back exact."""
        values = self._sys.get_values(_str_list("names", names))
        if isinstance(values, bytes):
            return np.frombuffer(values, dtype="<f8").copy()
        return np.array(values, dtype=object)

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
