"""exo_cosim.osim: the muscle path geometry of an OpenSim 4.x ``.osim`` model, as OpenSim 4.6
computes it (the ``exo-osim`` crate; see ``osim/README.md``).

``Model(path)`` reads the model and its muscles' paths (``skip_unsupported=True`` leaves out,
and lists in ``skipped()``, a muscle whose path has an element the reader does not support,
instead of raising ``ValueError``). Coordinates and speeds are given as ``{name: value}``
mappings in OpenSim's units (rad, m; rad/s, m/s): coordinates not given are at their defaults,
speeds not given are 0, and a coupled coordinate not given (Rajagopal's ``knee_angle_r_beta``)
follows its independent one through its ``CoordinateCouplerConstraint``.

- ``path_lengths(q)``: ``GeometryPath.getLength`` of each muscle (m);
- ``lengthening_speeds(q, qd)``: ``GeometryPath.getLengtheningSpeed`` (m/s);
- ``moment_arms(q)``: ``Muscle.computeMomentArm`` about every coordinate, an array of shape
  (muscles, coordinates) in the orders of ``muscle_names()`` and ``coordinate_names()``.
"""
from __future__ import annotations

from os import PathLike
from typing import Mapping

import numpy as np

from . import _native

__all__ = ["Model"]


class Model:
    """A model's muscles (see the module's documentation)."""

    def __init__(self, path: str | PathLike[str], skip_unsupported: bool = False) -> None:
        self._native = _native.OsimPaths(str(path), skip_unsupported)
        self._coordinates = self._native.coordinate_names()
        self._muscles = self._native.muscle_names()

    def coordinate_names(self) -> list[str]:
        """Every coordinate of the model, in the order of the moment-arm columns."""
        return list(self._coordinates)

    def muscle_names(self) -> list[str]:
        """The muscles (every ForceSet object with a GeometryPath), in the order of results."""
        return list(self._muscles)

    def skipped(self) -> list[str]:
        """The muscles left out with ``skip_unsupported``, each with the reason."""
        return self._native.skipped()

    def default_values(self) -> dict[str, float]:
        """Each coordinate's default value."""
        return dict(zip(self._coordinates, self._native.default_values()))

    def coordinate_ranges(self) -> dict[str, tuple[float, float]]:
        """Each coordinate's range (min, max)."""
        return dict(zip(self._coordinates, self._native.coordinate_ranges()))

    def _evaluate(self, q: Mapping[str, float] | None, qd: Mapping[str, float] | None):
        qv, qdv = self._native.state(dict(q or {}), dict(qd or {}))
        return self._native.evaluate(qv, qdv)

    def path_lengths(self, q: Mapping[str, float] | None = None) -> np.ndarray:
        """Each muscle's path length (m) at coordinates q."""
        return np.asarray(self._evaluate(q, None)[0])

    def lengthening_speeds(self, q: Mapping[str, float] | None,
                           qd: Mapping[str, float] | None) -> np.ndarray:
        """Each muscle's lengthening speed (m/s) at coordinates q and speeds qd."""
        return np.asarray(self._evaluate(q, qd)[1])

    def moment_arms(self, q: Mapping[str, float] | None = None) -> np.ndarray:
        """Moment arms (m, or m/rad), shape (muscles, coordinates), at coordinates q."""
        arms = np.asarray(self._evaluate(q, None)[2])
        return arms.reshape(len(self._muscles), len(self._coordinates))

    def evaluate(self, q: Mapping[str, float] | None = None,
                 qd: Mapping[str, float] | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(lengths, lengthening speeds, moment arms) in one evaluation."""
        length, speed, arms = self._evaluate(q, qd)
        shape = (len(self._muscles), len(self._coordinates))
        return np.asarray(length), np.asarray(speed), np.asarray(arms).reshape(shape)
