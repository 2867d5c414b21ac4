"""Goal-oriented self-organizing control as FMI 2.0 Co-Simulation.

The shipped FMUs and the paper's SSP systems are package data (:func:`fmu`, :func:`ssp`,
:func:`fmus`, :func:`systems`); :func:`simulate` and :class:`System` run FMUs and systems in the
Rust master in-process.
"""

from __future__ import annotations

import pathlib

from gos_fmi import _native

__version__ = _native.__version__

_DATA = pathlib.Path(__file__).resolve().parent / "data"


def _named(kind: str, suffix: str, name: str) -> str:
    folder = _DATA / kind
    path = folder / f"{name.removesuffix(suffix)}{suffix}"
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in folder.glob(f"*{suffix}"))) or "none"
        raise ValueError(f"no {kind.upper()} named {name!r} in gos_fmi (known: {known})")
    return str(path)


def fmus() -> list[str]:
    """The names of the shipped FMUs (e.g. ``"WheeledRobot"``)."""
    return sorted(p.stem for p in (_DATA / "fmu").glob("*.fmu"))


def systems() -> list[str]:
    """The names of the paper's systems (e.g. ``"wheeled_framework"``)."""
    return sorted(p.stem for p in (_DATA / "ssp").glob("*.ssp"))


def fmu(name: str) -> str:
    """The path of the shipped FMU `name` (``fmu("WheeledRobot")``), which fmpy can open."""
    return _named("fmu", ".fmu", name)


def ssp(name: str) -> str:
    """The path of the paper's system `name` as a self-contained ``.ssp``."""
    return _named("ssp", ".ssp", name)


from gos_fmi._run import MasterError, State, System, simulate  # noqa: E402

__all__ = ["MasterError", "State", "System", "simulate", "fmu", "fmus", "ssp", "systems"]
