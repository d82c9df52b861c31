"""Type stubs of exo_cosim._native, the PyO3 module over cosim-master's library API."""
from os import PathLike
from typing import Any

class CosimError(Exception):
    """An error of the co-simulation master: ``exit_code`` as ``cosim-master`` exits with,
    ``category`` one of "simulation", "usage", "invalid-input", "io"."""
    exit_code: int
    category: str
    results: Any

class SimulationError(CosimError):
    """The simulation started and failed (exit code 1)."""

class UsageError(CosimError):
    """A bad option, parameter name or value, or record pattern (exit code 2)."""

class InvalidInputError(CosimError):
    """An invalid scenario, FMU or parameter file (exit code 3)."""

class FileError(CosimError):
    """A file could not be read or written (exit code 4)."""

class RunResult:
    """The results of one run, in memory."""
    @property
    def names(self) -> list[str]: ...
    def time(self) -> bytes:
        """The communication points as little-endian float64 bytes."""
    def column(self, i: int) -> tuple[str, bytes | list[str]]:
        """Column ``i`` as ("f8" | "i4" | "b1", little-endian bytes) or ("str", strings)."""
    @property
    def metrics(self) -> dict[str, float]:
        """The built-in metrics (NaN for a failed run)."""
    @property
    def error(self) -> tuple[str, int] | None:
        """(message, exit code) of a failed run, else None."""
    @property
    def warnings(self) -> list[str]: ...
    def raise_error(self) -> None:
        """Raises the run's error as its CosimError subclass; nothing for a success."""

class Session:
    """A scenario loaded once (archive unpacked, FMU binaries loaded) for many runs."""
    def __init__(self, path: str | PathLike[str], quiet: bool = True,
                 load: bool = True, reuse: bool = True) -> None: ...
    @property
    def path(self) -> str: ...
    @property
    def notes(self) -> list[str]:
        """One line per FMU whose fmi2Reset failed (instantiated afresh for every later run)."""
    @property
    def warnings(self) -> list[str]: ...
    def check(self, params: dict[str, bool | int | float | str] | None = None,
              start_time: float | None = None, stop_time: float | None = None,
              step: float | None = None, record: list[str] | None = None,
              algorithm: str = "jacobi") -> list[str]:
        """Checks options without running; returns the recorded columns."""
    def run(self, params: dict[str, bool | int | float | str] | None = None,
            start_time: float | None = None, stop_time: float | None = None,
            step: float | None = None, record: list[str] | None = None,
            algorithm: str = "jacobi", settle: float = 2.0,
            log: list[str] | None = None) -> RunResult:
        """One run, the GIL released, on the instances of the previous run after fmi2Reset
        (or fresh ones). ``log``: ``--fmu-log``'s categories ([] for all), None for off.
        Ctrl-C stops it at its next communication point and raises KeyboardInterrupt."""

def inspect(path: str | PathLike[str]) -> dict[str, Any]:
    """The scenario's experiment, variables, connections and parameter bindings."""

def bench_run(suite: str | PathLike[str], output: str | PathLike[str],
              controllers: list[str] = ..., jobs: int | None = None,
              only: list[str] = ...) -> None:
    """``cosim-master bench SUITE -o OUTPUT`` (controllers as NAME=PATH.fmu), GIL released."""

def bench_check(fmu: str | PathLike[str]) -> str:
    """``cosim-master bench --check FMU``: the controller-contract report."""

def bench_indicators() -> list[str]:
    """The indicator columns of the benchmark's scores, in order."""
