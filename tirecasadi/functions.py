"""The model's casadi.Functions, evaluated in process (generated/functions.json.gz).

derive/functions.py defines each Function once; ``make regenerate`` serializes them here
and code-generates the same Functions into generated/tcg_<name>.c (one file per Function; tirecasadi_registry.h) for the C
driver.  The runtime composes them (tirecasadi.inprocess) and never rebuilds them.
"""
from __future__ import annotations

import gzip
import json
from functools import lru_cache
from importlib import resources

import casadi as ca


@lru_cache(maxsize=None)
def _serialized() -> dict:
    raw = resources.files("tirecasadi.generated").joinpath("functions.json.gz").read_bytes()
    doc = json.loads(gzip.decompress(raw))
    if doc["casadi"] != ca.__version__:
        raise RuntimeError(f"generated/functions.json was written by CasADi {doc['casadi']}, this is "
                           f"{ca.__version__}; install the pinned version (pip install -e .)")
    return doc["functions"]


@lru_cache(maxsize=None)
def get(name: str) -> ca.Function:
    """One Function by name: contact_<formulation>, ring_table, ring_end, report, pressure,
    initial_guess, membrane_force_<formulation>, short_side_theta0, upward_load_<formulation>."""
    return ca.Function.deserialize(_serialized()[name])


def names() -> list:
    return sorted(_serialized())
