"""Shared fixtures: the repository's test data and closed-form meshes."""

import pathlib
import shutil

import numpy as np
import pytest

import spdeshape as sd

DATA = pathlib.Path(__file__).resolve().parents[2] / "tests" / "data"


def icosphere(subdivisions: int, radius: float = 1.0) -> sd.Mesh:
    """The icosahedron subdivided ``subdivisions`` times, vertices on the sphere."""
    t = (1 + 5**0.5) / 2
    v = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
         [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]]
    f = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4],
         [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8],
         [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    verts = [np.array(p, float) / np.linalg.norm(p) for p in v]
    for _ in range(subdivisions):
        mid = {}

        def m(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                p = verts[a] + verts[b]
                verts.append(p / np.linalg.norm(p))
                mid[key] = len(verts) - 1
            return mid[key]

        nf = []
        for a, b, c in f:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            nf += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        f = nf
    return sd.Mesh(radius * np.array(verts), faces=np.array(f))


@pytest.fixture(scope="session")
def data() -> pathlib.Path:
    return DATA


@pytest.fixture(scope="session")
def cow() -> sd.Mesh:
    return sd.read(DATA / "cgal" / "cow.off")


needs_tetgen = pytest.mark.skipif(
    shutil.which("tetgen") is None, reason="TetGen is not installed (apt-get install tetgen)"
)
