"""The controller benchmark (``cosim-master bench``, docs/benchmark.md) from Python.

- ``run(suite, output, controllers={"mine": "my.fmu"}, jobs=None, only=())`` runs every
  controller x scenario x seed of a suite file (bench/standard.toml) into the directory
  ``output`` (scores.csv, the EUROBENCH files, report.md, report.html) on the master's threads,
  with the GIL released, and returns the scores as a pandas DataFrame (one row per run:
  controller, scenario, seed, status, error, end_time, one column per indicator; missing
  values, and the error of a run that succeeded, are NaN). The indicators are the Rust implementation the command line uses.
- ``check(fmu)`` returns the controller-contract report of ``cosim-master bench --check``
  (``UsageError`` when the FMU does not fit).
- ``INDICATORS``: the indicator columns, in order.
"""
from __future__ import annotations

import os
from typing import Mapping, Sequence

from . import _native

__all__ = ["run", "check", "INDICATORS"]

#: The indicator columns of the scores, in order (``sum_a2`` and ``metabolic_rate`` stay empty
#: until the muscle layer exists).
INDICATORS: list[str] = list(_native.bench_indicators())


def run(suite: str | os.PathLike, output: str | os.PathLike,
        controllers: Mapping[str, str | os.PathLike] | None = None, jobs: int | None = None,
        only: Sequence[str] = ()):
    """Runs the suite into ``output`` and returns its scores (a pandas DataFrame)."""
    import pandas as pd
    specs = [f"{name}={os.fspath(path)}" for name, path in (controllers or {}).items()]
    _native.bench_run(os.fspath(suite), os.fspath(output), specs, jobs, list(only))
    missing = {n: ["", "NaN"] for n in ["error", "end_time", *INDICATORS]}
    table = pd.read_csv(os.path.join(os.fspath(output), "scores.csv"),
                        dtype={"controller": str, "scenario": str, "status": str, "error": str},
                        keep_default_na=False, na_values=missing)
    return table


def check(fmu: str | os.PathLike) -> str:
    """The controller-contract report of ``fmu`` (``cosim-master bench --check``)."""
    return _native.bench_check(os.fspath(fmu))
