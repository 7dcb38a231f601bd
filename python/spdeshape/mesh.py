"""The mesh type, file reading and writing, and converters from and to nibabel, trimesh and
LaPy."""

from __future__ import annotations

import os
import warnings
from typing import Any, Dict, Optional, Tuple, Union

import numpy as np

from . import _core
from .errors import MeshError, ParameterError

__all__ = [
    "Mesh",
    "read",
    "info",
    "repair",
    "set_max_memory",
    "write",
    "write_fields",
    "from_gifti",
    "to_gifti",
    "from_trimesh",
    "to_trimesh",
    "from_lapy",
    "to_lapy",
]

PathLike = Union[str, "os.PathLike[str]"]
Fields = Dict[str, np.ndarray]


def _cells(a: Any, width: int, name: str, n: int) -> np.ndarray:
    c = np.asarray(a)
    if c.ndim != 2 or c.shape[1] != width:
        raise ParameterError(f"{name} has shape {c.shape}; it must be (m, {width})")
    if c.size and not np.issubdtype(c.dtype, np.integer):
        if not np.all(np.equal(np.mod(c, 1), 0)):
            raise ParameterError(f"{name} must hold integer vertex indices")
    c = np.ascontiguousarray(c, dtype=np.int64)
    if c.size:
        bad = np.flatnonzero(((c < 0) | (c >= n)).any(axis=1))
        if bad.size:
            i = int(bad[0])
            raise MeshError(
                f"{name} row {i} is {c[i].tolist()}, but the mesh has {n} vertices "
                "(indices are 0-based)"
            )
    return c


class Mesh:
    """A triangle surface, a tetrahedral volume or a point cloud, as numpy arrays.

    Attributes:
        vertices: ``(n, 3) float64`` coordinates.
        faces: ``(m, 3) int64`` vertex indices (0-based, counter-clockwise seen from the
            side the normal points to), or None.
        tets: ``(m, 4) int64`` vertex indices (positive orientation), or None.
        point_fields: per-vertex arrays, ``(n,)`` or ``(n, d)``, by name.
        cell_fields: per-face or per-tet arrays, by name.
        metadata: free-form strings (FreeSurfer and GIFTI headers, spdeshape settings).

    ``kind`` is ``"triangle"``, ``"tetrahedral"`` or ``"points"``. The constructor copies
    the arrays only where their dtype or layout must change, checks shapes and index
    ranges and never drops or reorders vertices.
    """

    __slots__ = ("vertices", "faces", "tets", "point_fields", "cell_fields", "metadata")

    def __init__(
        self,
        vertices: Any,
        faces: Any = None,
        tets: Any = None,
        point_fields: Optional[Fields] = None,
        cell_fields: Optional[Fields] = None,
        metadata: Optional[Dict[str, str]] = None,
    ) -> None:
        v = np.ascontiguousarray(vertices, dtype=np.float64)
        if v.ndim != 2 or v.shape[1] != 3:
            raise ParameterError(f"vertices have shape {v.shape}; they must be (n, 3)")
        if not np.isfinite(v).all():
            i = int(np.flatnonzero(~np.isfinite(v).all(axis=1))[0])
            raise MeshError(f"vertex {i} has a non-finite coordinate {v[i].tolist()}")
        if faces is not None and tets is not None:
            raise ParameterError("give faces or tets, not both")
        n = v.shape[0]
        self.vertices = v
        self.faces = None if faces is None else _cells(faces, 3, "faces", n)
        self.tets = None if tets is None else _cells(tets, 4, "tets", n)
        self.point_fields = dict(point_fields or {})
        self.cell_fields = dict(cell_fields or {})
        self.metadata = {str(k): str(val) for k, val in (metadata or {}).items()}
        for name, f in self.point_fields.items():
            if np.shape(f)[:1] != (n,):
                raise ParameterError(
                    f"point field {name!r} has shape {np.shape(f)}; it needs {n} rows"
                )
        m = 0 if self.cells is None else self.cells.shape[0]
        for name, f in self.cell_fields.items():
            if np.shape(f)[:1] != (m,):
                raise ParameterError(
                    f"cell field {name!r} has shape {np.shape(f)}; it needs {m} rows"
                )

    @property
    def kind(self) -> str:
        """``"triangle"``, ``"tetrahedral"`` or ``"points"``."""
        if self.faces is not None:
            return "triangle"
        if self.tets is not None:
            return "tetrahedral"
        return "points"

    @property
    def cells(self) -> Optional[np.ndarray]:
        """The faces or the tets, whichever the mesh has."""
        return self.faces if self.faces is not None else self.tets

    @property
    def n_vertices(self) -> int:
        """Number of vertices."""
        return int(self.vertices.shape[0])

    @property
    def dim(self) -> int:
        """2 for a surface, 3 for a volume, 0 for points."""
        return {"triangle": 2, "tetrahedral": 3}.get(self.kind, 0)

    def copy(self) -> "Mesh":
        """A deep copy."""
        return Mesh(
            self.vertices.copy(),
            faces=None if self.faces is None else self.faces.copy(),
            tets=None if self.tets is None else self.tets.copy(),
            point_fields={k: np.array(f) for k, f in self.point_fields.items()},
            cell_fields={k: np.array(f) for k, f in self.cell_fields.items()},
            metadata=dict(self.metadata),
        )

    def __repr__(self) -> str:
        c = self.cells
        what = "" if c is None else f", {c.shape[0]} {'faces' if self.faces is not None else 'tets'}"
        fields = f", fields {sorted(self.point_fields)}" if self.point_fields else ""
        return f"Mesh({self.kind}, {self.n_vertices} vertices{what}{fields})"

    @classmethod
    def _from_dict(cls, d: Dict[str, Any]) -> "Mesh":
        return cls(
            d["vertices"],
            faces=d.get("faces"),
            tets=d.get("tets"),
            point_fields=d.get("point_fields"),
            cell_fields=d.get("cell_fields"),
            metadata=d.get("metadata"),
        )


def read(path: PathLike) -> Union[Mesh, Fields]:
    """Reads any format of ``spdeshape formats`` (OFF, OBJ, PLY, STL, VTK, VTU, MEDIT,
    TetGen, FreeSurfer surfaces and curvature files, GIFTI, XYZ, NPY, TSV; ``.gz`` too).

    Returns a :class:`Mesh` for a mesh or point-cloud file, and a dict of per-vertex arrays
    for a file of fields only (curvature, ``.shape.gii``, ``.npy``, ``.tsv``).

    What reading changed (polygons split into triangles, cells converted) is reported as a
    ``UserWarning`` per change, naming the file; vertices are never merged, dropped or
    reordered.

    Raises:
        FileError: the file is missing or malformed; the message gives the line or byte.
    """
    d = _core.read(os.fspath(path))
    for note in d["notes"]:
        warnings.warn(f"{os.fspath(path)}: {note}", UserWarning, stacklevel=2)
    if d["kind"] == "fields":
        return dict(d["point_fields"])
    return Mesh._from_dict(d)


def info(path: PathLike) -> Dict[str, Any]:
    """What a file holds, as ``spdeshape info --json`` reports it: ``kind``, ``format``,
    ``vertices``, ``triangles`` or ``tetrahedra``, ``bounding_box``, ``area`` or
    ``volume``, ``topology`` (components, Euler characteristic, boundary loops,
    non-manifold and inconsistent elements), degenerate and inverted elements (counts and
    the first ids), the point and element fields (size, range), ``metadata`` and ``notes``.
    A mesh with defects is described, not refused."""
    return _core.info(os.fspath(path))


def repair(mesh: Mesh, weld_tolerance: float = 1e-9, orient: bool = True) -> Tuple[Mesh, Dict[str, Any]]:
    """Repairs a triangle or tet mesh, as the command line's ``--repair``: welds vertices
    closer than ``weld_tolerance`` times the bounding-box diagonal (0: bit-identical only),
    drops zero-area (zero-volume), collapsed and repeated elements and the vertices only
    they used, drops unused vertices, and with ``orient`` orients triangles consistently
    (closed surfaces outward) and flips inverted tets. Kept vertices keep their order;
    fields follow.

    Returns ``(repaired, report)``: ``report["vertex_map"]`` is an ``(n_input,)`` int64
    array of each input vertex's vertex in ``repaired`` (-1 for dropped), so per-vertex
    results map back with ``values[report["vertex_map"]]``; the other keys list every
    change in input numbering (``welded`` as ``(vertex, into, distance)``,
    ``dropped_elements`` as ``(element, reason)``, ``dropped_vertices``, ``flipped``,
    ``orientation_conflicts``) and ``summary`` says it in lines.

    Raises:
        MeshError: a point cloud, or a tolerance that is negative or not finite.
    """
    d, report = _core.repair(mesh, weld_tolerance, orient)
    return Mesh._from_dict(d), report


def set_max_memory(size: Optional[Union[int, str]] = None) -> None:
    """Refuses, at once and with a ``ParameterError`` that names what and how much, any
    large allocation (eigenvectors, the Lanczos basis, Cholesky factors, neighbour lists)
    estimated above ``size``: bytes, or text such as ``"8G"`` or ``"512M"``. ``None`` (the
    default) limits to the memory the machine has available. As ``spdeshape --max-memory``."""
    _core.set_max_memory(size)


def write(path: PathLike, mesh: Mesh, fields: Optional[Fields] = None) -> None:
    """Writes ``mesh`` with its point fields and ``fields`` (more per-vertex arrays, by
    name; they win over the mesh's own of the same name), in the format told by the file
    name. The file is written to a temporary name and renamed, so a failure leaves none."""
    if fields:
        mesh = Mesh(
            mesh.vertices,
            faces=mesh.faces,
            tets=mesh.tets,
            point_fields={**mesh.point_fields, **fields},
            cell_fields=mesh.cell_fields,
            metadata=mesh.metadata,
        )
    _core.write(os.fspath(path), mesh)


def write_fields(path: PathLike, fields: Fields) -> None:
    """Writes per-vertex ``(n,)`` arrays alone (``.npy``, ``.tsv``, ``.curv``, ``.shape.gii``)."""
    _core.write_fields(
        os.fspath(path), {k: np.ascontiguousarray(v, dtype=np.float64) for k, v in fields.items()}
    )


def from_gifti(img: Any) -> Mesh:
    """A :class:`Mesh` from a nibabel ``GiftiImage`` holding a pointset and a triangle array."""
    from nibabel.nifti1 import intent_codes

    coords = faces = None
    for da in img.darrays:
        if da.intent == intent_codes["NIFTI_INTENT_POINTSET"]:
            coords = da.data
        elif da.intent == intent_codes["NIFTI_INTENT_TRIANGLE"]:
            faces = da.data
    if coords is None or faces is None:
        raise ParameterError("the GIFTI image needs a POINTSET and a TRIANGLE data array")
    return Mesh(coords, faces=faces)


def to_gifti(mesh: Mesh) -> Any:
    """A nibabel ``GiftiImage`` of a triangle mesh (coordinates float32 and faces int32, the
    types the GIFTI standard allows, as FreeSurfer writes them) with its scalar point fields
    as further data arrays."""
    import nibabel as nib

    if mesh.faces is None:
        raise ParameterError("to_gifti needs a triangle mesh")
    arrays = [
        nib.gifti.GiftiDataArray(
            mesh.vertices.astype(np.float32), intent="NIFTI_INTENT_POINTSET", datatype="NIFTI_TYPE_FLOAT32"
        ),
        nib.gifti.GiftiDataArray(
            mesh.faces.astype(np.int32), intent="NIFTI_INTENT_TRIANGLE", datatype="NIFTI_TYPE_INT32"
        ),
    ]
    for name, f in mesh.point_fields.items():
        f = np.asarray(f)
        if f.ndim == 1:
            da = nib.gifti.GiftiDataArray(
                f.astype(np.float32), intent="NIFTI_INTENT_SHAPE", datatype="NIFTI_TYPE_FLOAT32"
            )
            da.meta = nib.gifti.GiftiMetaData({"Name": name})
            arrays.append(da)
    return nib.gifti.GiftiImage(darrays=arrays)


def from_trimesh(tm: Any) -> Mesh:
    """A :class:`Mesh` from a ``trimesh.Trimesh`` (vertices and faces as they are)."""
    return Mesh(np.asarray(tm.vertices), faces=np.asarray(tm.faces))


def to_trimesh(mesh: Mesh) -> Any:
    """A ``trimesh.Trimesh`` of a triangle mesh, built with ``process=False`` so that no
    vertex is merged, dropped or reordered."""
    import trimesh

    if mesh.faces is None:
        raise ParameterError("to_trimesh needs a triangle mesh")
    return trimesh.Trimesh(vertices=mesh.vertices.copy(), faces=mesh.faces.copy(), process=False)


def from_lapy(m: Any) -> Mesh:
    """A :class:`Mesh` from a LaPy ``TriaMesh`` or ``TetMesh``."""
    t = np.asarray(m.t)
    if t.shape[1] == 3:
        return Mesh(np.asarray(m.v), faces=t)
    return Mesh(np.asarray(m.v), tets=t)


def to_lapy(mesh: Mesh) -> Any:
    """A LaPy ``TriaMesh`` or ``TetMesh`` of the same vertices and cells."""
    import lapy

    if mesh.faces is not None:
        return lapy.TriaMesh(mesh.vertices.copy(), mesh.faces.copy())
    if mesh.tets is not None:
        return lapy.TetMesh(mesh.vertices.copy(), mesh.tets.copy())
    raise ParameterError("to_lapy needs a triangle or tet mesh")
