"""Pictures: the software renderer of ``spdeshape render`` and the viewer page of
``spdeshape view`` (docs/reference.md, "Pictures")."""

from __future__ import annotations

import os
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from .errors import ParameterError
from .mesh import Mesh, PathLike

__all__ = ["render", "view"]


def render(
    mesh: Mesh,
    field: Union[str, Any, None] = None,
    *,
    units: Optional[str] = None,
    landmarks: Optional[Sequence[int]] = None,
    view: Optional[str] = None,
    camera: Optional[Tuple[float, float]] = None,
    cut: Optional[Tuple[Sequence[float], Sequence[float]]] = None,
    section_only: bool = False,
    colormap: str = "viridis",
    range: Optional[Tuple[float, float]] = None,
    size: Tuple[int, int] = (1600, 1200),
    output: Optional[PathLike] = None,
) -> np.ndarray:
    """A picture of a triangle mesh, or a tet mesh's boundary or cut, without a GPU.

    ``field`` is the name of a point field of the mesh or an ``(n,)`` array (NaN drawn
    grey); ``view`` ``lateral`` (the default; a cut is seen facing it), ``medial``,
    ``front``, ``back``, ``top`` or ``bottom`` (RAS), or ``camera=(azimuth, elevation)`` in
    degrees; ``cut=(point, normal)`` cuts a
    tet mesh by a plane (the field interpolated on the section, seen facing it);
    ``landmarks`` vertex indices drawn as spheres, red first to yellow last.

    Returns:
        the picture, ``(height, width, 3) uint8``; also written as PNG to ``output``.
    """
    name = None
    values = None
    if isinstance(field, str):
        if field not in mesh.point_fields:
            raise ParameterError(f"no point field {field!r}; the mesh has {sorted(mesh.point_fields)}")
        name, values = field, mesh.point_fields[field]
    elif field is not None:
        values = field
    if values is not None:
        values = np.ascontiguousarray(values, dtype=np.float64)
        if values.ndim == 2:  # a vector field: its magnitude
            values = np.linalg.norm(values, axis=1)
    c = None
    if cut is not None:
        p, nrm = (np.asarray(cut[0], dtype=float), np.asarray(cut[1], dtype=float))
        if p.shape != (3,) or nrm.shape != (3,):
            raise ParameterError("cut is (point, normal), each three numbers")
        c = ((float(p[0]), float(p[1]), float(p[2])), (float(nrm[0]), float(nrm[1]), float(nrm[2])))
    return _core.render(
        mesh, values, name, units, None if landmarks is None else [int(i) for i in landmarks],
        view, camera, c, section_only, colormap, range, (int(size[0]), int(size[1])),
        None if output is None else os.fspath(output),
    )


def view(mesh: Mesh, output: PathLike, landmarks: Optional[Sequence[int]] = None, title: Optional[str] = None) -> None:
    """Writes one self-contained HTML file to explore ``mesh`` in a browser: its scalar
    point fields, landmarks, a cutting plane for tet meshes, picking (three.js bundled in;
    no network needed)."""
    _core.view(mesh, os.fspath(output), None if landmarks is None else [int(i) for i in landmarks], title)
