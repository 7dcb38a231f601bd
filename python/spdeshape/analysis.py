"""Operators, spectra, descriptors, geodesics, thickness, tHFS, landmarks, gray-matter meshing
and the subject pipeline. Formulas and defaults: the spdeshape docs (docs/math.md)."""

from __future__ import annotations

import os
from typing import Any, Dict, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np

from . import _core
from .errors import ParameterError
from .mesh import Mesh, PathLike, read

__all__ = [
    "ac_curves",
    "operators",
    "eigenpairs",
    "hks",
    "sihks",
    "wks",
    "siwks",
    "siwks_distance",
    "geodesic",
    "curvatures",
    "heat_field",
    "thickness",
    "thfs",
    "landmarks",
    "gm_mesh",
    "subject",
]


def _csc(t: Tuple[np.ndarray, np.ndarray, np.ndarray], n: int) -> Any:
    import scipy.sparse

    data, indices, indptr = t
    return scipy.sparse.csc_matrix((data, indices, indptr), shape=(n, n))


def _mesh(m: Union[Mesh, PathLike], what: str) -> Mesh:
    if isinstance(m, Mesh):
        return m
    if isinstance(m, (str, os.PathLike)):
        r = read(m)
        if not isinstance(r, Mesh):
            raise ParameterError(f"{what}: {os.fspath(m)} holds fields only, not a mesh")
        return r
    raise ParameterError(f"{what} must be a spdeshape.Mesh or a path, not {type(m).__name__}")


def operators(mesh: Mesh, mass: str = "consistent", stiffness_scale: float = 1.0) -> Tuple[Any, Any]:
    """The P1 finite-element stiffness ``K`` and mass ``M`` of a triangle or tet mesh.

    ``K`` is the cotangent stiffness (symmetric positive semidefinite, ``K @ 1 = 0``, the
    sign convention of LaPy's ``Solver.stiffness``: positive diagonal); ``M`` is the
    ``mass`` matrix: ``"consistent"`` (Galerkin, the default), ``"lumped"`` (row sums),
    or the thesis's ``"thesis-eq4.5"`` and ``"thesis-eq4.14"`` (tets only).
    ``stiffness_scale`` multiplies ``K`` (0.5 is the thesis's 1/12 convention).

    Returns:
        ``(K, M)``, both ``scipy.sparse.csc_matrix`` of shape ``(n, n)``.
    """
    k, m, _info = _core.operators(mesh, mass, stiffness_scale)
    n = mesh.n_vertices
    return _csc(k, n), _csc(m, n)


@overload
def eigenpairs(
    mesh: Mesh,
    k: int = ...,
    *,
    mass: str = ...,
    stiffness_scale: float = ...,
    sigma: Optional[float] = ...,
    tol: float = ...,
    seed: int = ...,
    progress: bool = ...,
    return_info: Literal[False] = ...,
) -> Tuple[np.ndarray, np.ndarray]: ...
@overload
def eigenpairs(
    mesh: Mesh,
    k: int = ...,
    *,
    mass: str = ...,
    stiffness_scale: float = ...,
    sigma: Optional[float] = ...,
    tol: float = ...,
    seed: int = ...,
    progress: bool = ...,
    return_info: Literal[True],
) -> Tuple[np.ndarray, np.ndarray, Dict[str, Any]]: ...


def eigenpairs(
    mesh: Mesh,
    k: int = 50,
    *,
    mass: str = "consistent",
    stiffness_scale: float = 1.0,
    sigma: Optional[float] = None,
    tol: float = 1e-10,
    seed: int = 42,
    progress: bool = False,
    return_info: bool = False,
) -> Union[Tuple[np.ndarray, np.ndarray], Tuple[np.ndarray, np.ndarray, Dict[str, Any]]]:
    """The ``k`` smallest eigenpairs of ``K φ = λ M φ`` (Laplace-Beltrami with Neumann
    boundary), counting the null pair of each connected component, as LaPy's
    ``Solver.eigs(k)`` and scipy's ``eigsh`` count them.

    Shift-invert block Lanczos on a sparse Cholesky factor (METIS order); the shift
    ``sigma`` defaults to ``-0.01 |Ω|^(-2/d)``. The GIL is released during the solve.

    Returns:
        ``evals (k,)`` ascending, ``evecs (n, k)`` M-orthonormal columns (Fortran order), and
        with ``return_info`` a dict: residuals, shift, restarts, ``rust_seconds`` (assembly and
        solve), ``convert_seconds`` (arrays in and out) and ``certificates`` (one dict per
        component solved by Lanczos: ``count`` eigenvalues below ``shift`` by Sylvester's law
        of inertia, ``computed`` of them found, ``recovered``, ``holds``, ``seconds``).
    """
    if k < 1:
        raise ParameterError(f"k must be at least 1, got {k}")
    evals, evecs, info = _core.eigenpairs(
        mesh, k, mass, stiffness_scale, sigma, tol, seed, progress
    )
    return (evals, evecs, info) if return_info else (evals, evecs)


def _spectrum(evals: Any, evecs: Any) -> Tuple[np.ndarray, np.ndarray]:
    return np.ascontiguousarray(evals, dtype=np.float64), np.asarray(evecs, dtype=np.float64)


def hks(
    evals: Any,
    evecs: Any,
    times: int = 100,
    norm: str = "none",
    masses: Any = None,
) -> Tuple[np.ndarray, np.ndarray]:
    """Heat kernel signature ``HKS(x, t) = Σ_k exp(-λ_k t) φ_k(x)²`` over the non-null
    pairs, at ``times`` log-spaced times in ``[4 ln 10 / λ_K, 4 ln 10 / λ_1]``.

    ``norm``: ``"none"``, ``"trace"`` (divide by the heat trace ``Σ exp(-λ_k t)``) or
    ``"mass"`` (divide by ``Σ_x m_x HKS(x, t)``, ``masses`` the ``(n,)`` vertex masses).

    Returns:
        ``values (n, times)`` and the times ``(times,)``.
    """
    e, v = _spectrum(evals, evecs)
    m = None if masses is None else np.ascontiguousarray(masses, dtype=np.float64)
    return _core.hks(e, v, times, norm, m)


def sihks(
    evals: Any,
    evecs: Any,
    alpha: float = 2.0,
    dtau: float = 1 / 16,
    n_freq: int = 6,
    extend: float = 2.0,
) -> Tuple[np.ndarray, np.ndarray]:
    """Scale-invariant HKS (Bronstein and Kokkinos 2010): the DFT magnitudes over
    ``τ`` (``t = alpha**τ``, step ``dtau``) of ``d log HKS / dτ``, the first ``n_freq``.

    Returns:
        ``values (n, n_freq)`` and the frequency indices.
    """
    e, v = _spectrum(evals, evecs)
    return _core.sihks(e, v, alpha, dtau, n_freq, extend)


def wks(evals: Any, evecs: Any, energies: int = 100, variance: float = 6.0) -> Tuple[np.ndarray, np.ndarray]:
    """Wave kernel signature (Aubry et al. 2011) at ``energies`` log-energies from
    ``log λ_1`` to ``log λ_K``, band ``σ = variance · δe``.

    Returns:
        ``values (n, energies)`` and the log-energies.
    """
    e, v = _spectrum(evals, evecs)
    return _core.wks(e, v, energies, variance)


def siwks(
    evals: Any,
    evecs: Any,
    dim: int = 2,
    norm: str = "lambda",
    total_mass: Optional[float] = None,
    energies: int = 100,
    variance: float = 6.0,
) -> Tuple[np.ndarray, np.ndarray]:
    """The thesis's scale-invariant WKS ``N · WKS``: ``norm="lambda"`` ``N = λ_K^(-dim/2)``
    (scale invariant for surfaces, ``dim=2``, and volumes, ``dim=3``), ``"volume"``
    ``N = total_mass`` (area or volume), ``"thesis"`` ``N = 1/λ_K`` (Eq. 4.16).

    Returns:
        ``values (n, energies)`` and the log-energies.
    """
    e, v = _spectrum(evals, evecs)
    tm = float("nan") if total_mass is None else float(total_mass)
    return _core.siwks(e, v, dim, tm, norm, energies, variance)


def siwks_distance(mesh: Mesh, values: Any, knn: int = 20) -> Any:
    """The SIWKS distance map ``S_ij = Σ_e |W_i - W_j| / (W_i + W_j)`` on the union
    ``knn``-nearest-neighbour graph of the vertices: a symmetric ``scipy.sparse.csc_matrix``
    ``(n, n)``, zero off the graph."""
    w = np.ascontiguousarray(values, dtype=np.float64)
    return _csc(_core.siwks_distance(mesh.vertices, w, knn), mesh.n_vertices)


def geodesic(
    mesh: Mesh,
    sources: Union[int, Sequence[int]],
    time_factor: float = 1.0,
    boundary: str = "neumann",
    precision: str = "auto",
) -> np.ndarray:
    """Geodesic distance ``(n,)`` from the ``sources`` (vertex indices) by the heat method
    (Crane et al. 2013), ``t = time_factor · h̄²``, on a triangle or tet mesh.
    ``boundary="average"`` is Crane et al.'s mean of the Neumann and Dirichlet heat."""
    if isinstance(sources, (int, np.integer)):
        src = [int(sources)]
    else:
        src = [int(s) for s in sources]
    return _core.geodesic(mesh, src, time_factor, boundary, precision)


def curvatures(mesh: Mesh) -> Dict[str, np.ndarray]:
    """Meyer et al.'s discrete curvatures of a triangle mesh: ``gaussian``, ``mean``
    (positive on a sphere with outward normals), ``k1 >= k2`` and ``mixed_area``, each
    ``(n,)``."""
    return _core.curvatures(mesh)


def heat_field(mesh: Mesh) -> Dict[str, np.ndarray]:
    """The Dirichlet heat field of a gray-matter tet mesh (1 on pial, 0 on white, harmonic
    inside; the mesh's point field ``source_surface`` says which vertex is which):
    ``h (n,)``, ``tet_gradient (m, 3)``, ``vertex_gradient (n, 3)``, ``flux (m, 3)``."""
    return _core.heat_field(mesh)


def thickness(
    mesh: Mesh,
    method: str = "streamline",
    score: str = "drop",
    sides: str = "both",
    cap: float = 5.0,
    pial: Optional[Any] = None,
    white: Optional[Any] = None,
) -> Dict[str, Any]:
    """Cortical thickness of a gray-matter tet mesh.

    ``method``: ``"streamline"`` (RK4 along the heat gradient, edge-walk fallback),
    ``"edge-walk"`` (the thesis's walk, ``score`` ``"drop"``, ``"gradient"`` or ``"flux"``),
    ``"closest-point"`` (FreeSurfer-style, capped at ``cap``) or ``"eulerian"``
    (Yezzi-Prince ``L0 + L1``). ``sides``: start from ``"both"`` surfaces, ``"pial"`` or
    ``"white"``.

    Returns:
        a dict: ``per_vertex (n,)`` (NaN off the starts), ``per_input`` (one value per vertex
        of the input surfaces, the mean of the pial and white starts, NaN on the medial
        wall; None without a ``source_vertex`` field), ``located`` (input vertices that the
        decimation removed, located on the mesh and interpolated there from ``pial`` and
        ``white``, the input surfaces' ``(input vertices, 3)`` positions, which a decimated
        mesh needs), ``outcome (n,)`` (0 traced, 1 fallback, 2 failed, NaN), ``end (n, 3)``
        trajectory ends, ``fallback`` and ``failed`` counts, ``heat (n,)``.
    """
    return _core.thickness(mesh, method, score, sides, cap, pial, white)


def thfs(
    mesh: Mesh,
    k: int = 50,
    steps: int = 25,
    t0: float = 0.0,
    dt_factor: float = 2.5,
    trajectories: str = "streamline",
    mass: str = "consistent",
    stiffness_scale: float = 1.0,
    vector: bool = False,
    progress: bool = False,
) -> Tuple[np.ndarray, np.ndarray, np.ndarray, Optional[np.ndarray]]:
    """The tHFS ``F[p, s] = Σ_n exp(-λ_n t_s) φ_n(x_p) φ_n(y_p)`` along the trajectories from
    the pial vertices, ``k`` non-null eigenpairs, ``t_s = t0 + s · dt_factor / λ_max``.

    Returns:
        ``F (pairs, steps)``, the times ``(steps,)``, the start vertex of each row
        ``(pairs,)``, and the vector form (PCA axes of ``F``, flattened) when ``vector``.
    """
    return _core.thfs(mesh, k, steps, t0, dt_factor, trajectories, mass, stiffness_scale, vector, progress)


def ac_curves(
    mesh: Mesh,
    methods: Sequence[str] = ("ppd", "wgp", "hk", "sm", "periodic", "saliency"),
    n: int = 200,
    neighbours: Optional[int] = None,
) -> Dict[str, np.ndarray]:
    """The accumulated-curvature curves of ``spdeshape ac`` on a triangle mesh: the
    reference ``"max (by curvature)"`` and each method's ``n`` landmarks, as
    ``AC_k = ln Σ_{j<=k} (|z GC| + |z MC|)`` of the ``k`` first (docs/math.md §8)."""
    return _core.ac_curves(_mesh(mesh, "mesh"), list(methods), n, neighbours)


def landmarks(
    mesh: Mesh,
    method: str = "ppd",
    n: int = 200,
    *,
    neighbours: Optional[int] = None,
    ppd_variant: str = "code",
    weight: str = "abs",
    normalize: Optional[bool] = None,
    direct: bool = False,
    geodesic: bool = False,
    wgp_weight: str = "curvature",
    drop: float = 1e-9,
    mass: str = "consistent",
) -> Dict[str, Any]:
    """Greedy maximal-variance GP landmarks (or the most salient vertices) on a triangle
    mesh, a tet mesh or a point cloud.

    ``method``: ``"ppd"`` (the thesis's PPD/GAC kernel), ``"mgp"`` (gray-matter tets),
    ``"hk"``, ``"hk-spectral"``, ``"wgp"``, ``"sm"``, ``"periodic"``, ``"rbf"``, ``"matern"``,
    ``"matern32"`` or ``"saliency"``; ``neighbours`` the ``B`` of the kernel (method default).

    Returns:
        a dict: ``landmarks (m,) int64`` in the order chosen, ``variances (m,)`` (the
        posterior variance of each when chosen, non-increasing), ``residual (n,)`` (the
        posterior variance after the last), ``prior (n,)`` or None, ``saliency (n,)`` or
        None, ``stopped`` and ``notes``.
    """
    return _core.landmarks(
        mesh, method, n, neighbours, ppd_variant, weight, normalize, direct, geodesic, wgp_weight, drop, mass
    )


def gm_mesh(
    pial: Union[Mesh, PathLike],
    white: Union[Mesh, PathLike],
    mask: Any = None,
    *,
    wall_tol: Optional[float] = None,
    faces: Optional[int] = None,
    max_volume: Optional[float] = 0.8,
    radius_edge: float = 1.2,
    rounds: int = 3,
    push: float = 0.5,
    escalate: int = 8,
    max_move: float = 2.0,
    remesh: int = 4,
    time_limit: float = 1800.0,
    tetgen: Optional[PathLike] = None,
    progress: bool = False,
) -> Tuple[Mesh, Dict[str, Any]]:
    """The gray-matter tet mesh between a pial and a white surface (vertex-corresponding):
    intersections repaired, medial wall closed, tetrahedralized by TetGen (an AGPL program
    run in a child process: install it, e.g. ``apt-get install tetgen``, or pass ``tetgen``).

    ``mask`` is None (the medial wall is where pial and white coincide within ``wall_tol``),
    a path (FreeSurfer ``.label`` or a per-vertex file) or a boolean array (True = cortex).
    The settings are those of ``spdeshape gm-mesh`` (docs/reference.md): ``rounds`` push
    rounds of ``push``, then up to ``escalate`` rounds of each escalation step, no push or
    smoothing moving a vertex more than ``max_move`` from where it started, and last up to
    ``remesh`` rounds of local remeshing (edge collapses of the smallest triangles still
    involved, on both surfaces; the vertices taken out are in ``report["remeshed"]``).

    Returns:
        the tet mesh (point fields ``source_surface``, ``source_vertex``, ``boundary``) and
        the meshing report.
    """
    p = _mesh(pial, "pial")
    w = _mesh(white, "white")
    if mask is not None and isinstance(mask, os.PathLike):
        mask = os.fspath(mask)
    tg = None if tetgen is None else os.fspath(tetgen)
    d, report = _core.gm_mesh(
        p,
        w,
        mask,
        wall_tol,
        faces,
        max_volume,
        radius_edge,
        rounds,
        push,
        escalate,
        max_move,
        remesh,
        time_limit,
        tg,
        progress,
    )
    mesh = Mesh._from_dict(d)
    # Surfaces given as files are recorded, so that ``thickness`` can locate the input
    # vertices the mesh does not keep without being given them again (docs/math.md §2.5).
    if isinstance(pial, (str, os.PathLike)) and isinstance(white, (str, os.PathLike)):
        mesh.metadata["spdeshape:input_pial"] = os.path.abspath(os.fspath(pial))
        mesh.metadata["spdeshape:input_white"] = os.path.abspath(os.fspath(white))
    return mesh, report


def subject(
    pial: PathLike,
    white: PathLike,
    outdir: PathLike,
    *,
    eigenpairs: int = 50,
    thfs_steps: int = 25,
    siwks_energies: int = 100,
    landmarks: int = 200,
    method: str = "ppd",
    mask: Optional[PathLike] = None,
    faces: Optional[int] = None,
    max_volume: Optional[float] = 0.8,
    tetgen: Optional[PathLike] = None,
    progress: bool = False,
    mass: str = "consistent",
) -> Dict[str, Any]:
    """The whole one-subject pipeline of ``spdeshape subject`` into ``outdir`` (gray-matter
    mesh, spectrum, heat field and thickness, tHFS, SIWKS, landmarks); resumable: stages
    done before with the same settings are skipped. ``mass`` is the spectrum's (and so the
    tHFS's and SIWKS's) mass matrix: ``"consistent"``, ``"lumped"`` (the thesis's Tables
    2-3 report both), ``"thesis-eq4.5"`` or ``"thesis-eq4.14"``.

    Returns:
        the summary (also written as ``outdir/summary.json``): stages, settings, warnings.
    """
    f = os.fspath
    return _core.subject(
        f(pial), f(white), f(outdir), eigenpairs, thfs_steps, siwks_energies, landmarks, method,
        None if mask is None else f(mask), faces, max_volume, None if tetgen is None else f(tetgen), progress,
        mass,
    )
