"""Muscle mechanics as OpenSim 4.6 defines them (the exo-muscles crate): `Muscles(osim_path)`
reads the Millard2012EquilibriumMuscle and Thelen2003Muscle muscles of an .osim file and
evaluates their curves, rigid-tendon state, static optimization and activation dynamics."""
from ._native import Muscles  # noqa: F401

__all__ = ["Muscles"]
