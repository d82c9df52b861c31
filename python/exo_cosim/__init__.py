"""exo_cosim: exo-cosim's co-simulation master (cosim-master) in-process.

- ``run(ssp, params={...}, stop_time=..., step=..., record=[...])`` runs a scenario without a
  CSV round trip and returns a pandas DataFrame (``time`` and ``component.variable`` columns)
  or, with ``as_arrow=True``, a pyarrow Table. The values are those of ``cosim-master run``,
  bit for bit.
- ``Session(ssp)`` loads a scenario once (SSP unpacked, FMU binaries loaded) for many runs;
  its FMU instances are reset (fmi2Reset) and reused from run to run.
- ``inspect(ssp)`` describes the scenario: experiment, variables, connections, parameters.
- ``sweep(ssp, table, ...)`` runs a table of parameter sets on dask.distributed (see
  ``exo_cosim.sweep``).
- ``exo_cosim.gym`` (imported on its own, it needs gymnasium) is a Gymnasium environment over
  the exoskeleton and the person, registered as ``exo_cosim/Exo-v0``.

Errors raise ``CosimError`` subclasses carrying the master's message and its exit code
(``exit_code``, ``category``): ``SimulationError`` (1, the run started and failed; the results
up to the failure are in ``error.results``), ``UsageError`` (2: a bad parameter name or value,
option or record pattern), ``InvalidInputError`` (3: invalid scenario or FMU), ``FileError``
(4).
"""
from __future__ import annotations

import os
from typing import Any, Mapping, Sequence

import numpy as np

from . import _native
from ._native import (CosimError, FileError, InvalidInputError, SimulationError,  # noqa: F401
                      UsageError)

__all__ = ["run", "inspect", "sweep", "grid", "Session", "CosimError", "SimulationError",
           "UsageError", "InvalidInputError", "FileError", "DEFAULT_SETTLE_S"]

#: Start of the window of the built-in RMS metrics (the exoskeleton settles in the first 2 s).
DEFAULT_SETTLE_S = 2.0

_DTYPES = {"f8": "<f8", "i4": "<i4", "b1": "?"}

#: ``at=``: changes in the middle of a run, ``[(time, {"component.variable": value}), ...]``.
At = Sequence[tuple[float, Mapping[str, Any]]]


def _arrays(result) -> dict[str, Any]:
    """The columns of a native RunResult as numpy arrays (strings as lists), time first."""
    out: dict[str, Any] = {"time": np.frombuffer(result.time(), dtype="<f8")}
    for i, name in enumerate(result.names):
        kind, data = result.column(i)
        out[name] = data if kind == "str" else np.frombuffer(data, dtype=_DTYPES[kind])
    return out


def _table(columns: dict[str, Any], as_arrow: bool):
    if as_arrow:
        import pyarrow as pa
        return pa.table({k: pa.array(v) for k, v in columns.items()})
    import pandas as pd
    return pd.DataFrame(columns, copy=True)


class Session:
    """A scenario (``.ssp``, ``.ssd`` or a lone ``.fmu``) loaded once for many runs.

    Opening unpacks the archive and loads the FMU binaries; the first ``run`` instantiates the
    FMUs, and after every run, whatever its outcome, they are reset (fmi2Reset: every variable
    back at its start value) for the next, which sets its parameters and initializes again.
    Every run so gives the values a new ``cosim-master run`` process gives, bit for bit. An FMU
    whose fmi2Reset fails is instantiated afresh for every later run (``notes`` says which);
    ``reuse=False`` does that for every FMU. ``quiet`` suppresses the FMUs' log messages and
    the master's warnings on stderr (a process-wide setting). ``load=False`` reads only the
    scenario and the model descriptions, for ``check``.
    """

    def __init__(self, ssp: str | os.PathLike, quiet: bool = True, load: bool = True,
                 reuse: bool = True):
        self._native = _native.Session(os.fspath(ssp), quiet, load, reuse)
        self.path = os.fspath(ssp)

    @property
    def warnings(self) -> list[str]:
        """Warnings found while reading the scenario."""
        return self._native.warnings

    @property
    def notes(self) -> list[str]:
        """One line per FMU whose fmi2Reset failed (instantiated afresh for every later run)."""
        return self._native.notes

    def check(self, params: Mapping[str, Any] | None = None, *, start_time: float | None = None,
              stop_time: float | None = None, step: float | None = None,
              record: Sequence[str] | None = None, at: At | None = None) -> list[str]:
        """Checks parameter names and values, scheduled changes (``at``), times and record
        patterns without running; returns the columns a run would record. Raises
        ``UsageError`` naming the culprit."""
        return self._native.check(dict(params or {}), start_time, stop_time, step,
                                  list(record) if record is not None else None, "jacobi",
                                  _at(at))

    def run_raw(self, params: Mapping[str, Any] | None = None, *, start_time=None,
                stop_time=None, step=None, record=None, algorithm: str = "jacobi",
                settle: float = DEFAULT_SETTLE_S, log: bool | str | Sequence[str] | None = None,
                at: At | None = None):
        """One run as the native result (columns, built-in metrics, error), never raising for
        a failed simulation; raises for bad options before anything runs."""
        return self._native.run(dict(params or {}), start_time, stop_time, step,
                                list(record) if record is not None else None, algorithm, settle,
                                _log_categories(log), _at(at))

    def run(self, params: Mapping[str, Any] | None = None, *, start_time: float | None = None,
            stop_time: float | None = None, step: float | None = None,
            record: Sequence[str] | None = None, algorithm: str = "jacobi",
            as_arrow: bool = False, log: bool | str | Sequence[str] | None = None,
            at: At | None = None):
        """Runs once; returns a DataFrame (or a pyarrow Table) with ``time`` and one column per
        recorded ``component.variable``. ``params`` maps ``component.variable`` to a bool,
        int, float or str and is applied after the scenario's bindings (as ``--param``, but
        typed: a float reaches a Real bit for bit, an int or integral float an Integer, 0 or 1
        a Boolean, a str is parsed by the variable's type; anything else raises
        ``UsageError``);
        ``at`` schedules changes in the middle of the run (``--at``): a list of ``(time,
        {name: value})``, each set at the first communication point at or after ``time``
        (names may be globs, ``"exo.kp_*"``; only tunable parameters and inputs that no
        connection drives, anything else raises ``UsageError`` before the run);
        ``record`` holds glob patterns (default: every connected output). ``log`` is
        ``--fmu-log``: ``True`` prints every FMU log message to stderr (the process's, not a
        notebook's), prefixed with the instance name, with the FMUs' debug logging on; a
        category name, a comma-separated string or a list selects categories. A failed run
        raises ``SimulationError`` with the results up to the failure in ``.results``; its
        message ends with the failing FMU's last log lines, with or without ``log``. Ctrl-C
        stops the run at its next communication point (within about 50 ms of the current FMU
        call) and raises ``KeyboardInterrupt``; its results are discarded and the session is
        ready for the next run."""
        r = self.run_raw(params, start_time=start_time, stop_time=stop_time, step=step,
                         record=record, algorithm=algorithm, log=log, at=at)
        table = _table(_arrays(r), as_arrow)
        if r.error is not None:
            try:
                r.raise_error()
            except CosimError as e:
                e.results = table
                raise
        return table


def run(ssp: str | os.PathLike, params: Mapping[str, Any] | None = None, *,
        start_time: float | None = None, stop_time: float | None = None,
        step: float | None = None, record: Sequence[str] | None = None,
        algorithm: str = "jacobi", as_arrow: bool = False, quiet: bool = True,
        log: bool | str | Sequence[str] | None = None, at: At | None = None):
    """Loads ``ssp`` and runs it once in-process (the GIL is released while it runs).

    Returns a pandas DataFrame with ``time`` and ``component.variable`` columns, or a pyarrow
    Table with ``as_arrow=True``. See ``Session.run`` for the arguments; use a ``Session`` to
    run one scenario many times without loading it again.
    """
    return Session(ssp, quiet).run(params, start_time=start_time, stop_time=stop_time,
                                   step=step, record=record, algorithm=algorithm,
                                   as_arrow=as_arrow, log=log, at=at)


def _at(at: At | None) -> list[tuple[float, dict[str, Any]]] | None:
    """``at=`` as the native layer takes it: (time, {name: value}) pairs, in order."""
    if at is None:
        return None
    return [(float(t), dict(changes)) for t, changes in at]


def _log_categories(log: bool | str | Sequence[str] | None) -> list[str] | None:
    """``log=`` as ``--fmu-log``'s categories: None for off, [] for every category."""
    if log is None or log is False:
        return None
    if log is True:
        return []
    if isinstance(log, str):
        return [c.strip() for c in log.split(",") if c.strip()]
    return [str(c) for c in log]


def inspect(ssp: str | os.PathLike) -> dict[str, Any]:
    """Describes a scenario without loading the FMU binaries: ``name``, ``experiment``
    (start_time, stop_time, step), ``variables`` (a DataFrame: name, component, variable,
    causality, variability, type, unit, start, description), ``parameters`` (the scenario's
    bindings, ``component.variable`` → value), ``connections`` and ``warnings``."""
    import pandas as pd
    d = _native.inspect(os.fspath(ssp))
    d["variables"] = pd.DataFrame(d["variables"])
    return d


def __getattr__(name: str):
    # sweep and grid (exo_cosim._sweep) import dask lazily: `run` and `inspect` need only numpy and pandas.
    if name in ("sweep", "grid"):
        from . import _sweep as _sweep_module
        return getattr(_sweep_module, name)
    raise AttributeError(f"module 'exo_cosim' has no attribute {name!r}")
