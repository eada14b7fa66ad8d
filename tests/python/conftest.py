"""Shared fixtures for the module and CLI tests: small closed solids built with numpy."""
import os
import pathlib

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def box(lo, hi):
    """Axis-aligned box [lo, hi] as (V, T), outward faces."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    V = np.array([[hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]] for i in range(8)])
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    T = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))], dtype=np.int32)
    return V, T


@pytest.fixture
def slab():
    return box([-1, -0.3, -0.3], [1, 0.3, 0.3])


@pytest.fixture
def chain():
    X = np.array([[-0.6, 0.1, 0.0], [0.0, -0.1, 0.05], [0.6, 0.1, -0.05]])
    E = np.array([[0, 1], [1, 2]], dtype=np.int32)
    return X, E


@pytest.fixture
def cli():
    path = os.environ.get("GRAPHCVT_CLI", str(REPO / "build" / "bin" / "graphcvt-fit"))
    if not os.path.exists(path):
        pytest.fail(f"graphcvt-fit not found at {path}: build the project first")
    return path


@pytest.fixture
def character():
    """The bundled CC0 character (tests/data): OBJ mesh and skeleton JSON."""
    data = REPO / "tests" / "data"
    return data / "Male_Casual.obj", data / "Male_Casual.json"
