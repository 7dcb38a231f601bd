"""Type stubs of the native module. The documented API is the package itself
(``spdeshape.read``, ``spdeshape.eigenpairs``, ...); these are its building blocks."""

from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import NDArray

F64 = NDArray[np.float64]
I64 = NDArray[np.int64]
Csc = Tuple[F64, I64, I64]  # (data, indices, indptr) of scipy.sparse.csc_matrix

__version__: str

def read(path: str) -> Dict[str, Any]: ...
def info(path: str) -> Dict[str, Any]: ...
def write(path: str, mesh: Any) -> None: ...
def set_max_memory(size: Optional[Union[int, str]] = None) -> None: ...
def repair(mesh: Any, weld_tolerance: float = 1e-9, orient: bool = True) -> Tuple[Dict[str, Any], Dict[str, Any]]: ...
def write_fields(path: str, fields: Dict[str, F64]) -> None: ...
def operators(mesh: Any, mass: str = "consistent", stiffness_scale: float = 1.0) -> Tuple[Csc, Csc, Dict[str, Any]]: ...
def eigenpairs(
    mesh: Any,
    k: int,
    mass: str = "consistent",
    stiffness_scale: float = 1.0,
    sigma: Optional[float] = None,
    tol: float = 1e-10,
    seed: int = 42,
    progress: bool = False,
) -> Tuple[F64, F64, Dict[str, Any]]: ...
def hks(evals: F64, evecs: F64, times: int = 100, norm: str = "none", masses: Optional[F64] = None) -> Tuple[F64, F64]: ...
def sihks(
    evals: F64, evecs: F64, alpha: float = 2.0, dtau: float = 0.0625, n_freq: int = 6, extend: float = 2.0
) -> Tuple[F64, F64]: ...
def wks(evals: F64, evecs: F64, energies: int = 100, variance: float = 6.0) -> Tuple[F64, F64]: ...
def siwks(
    evals: F64,
    evecs: F64,
    dim: int,
    total_mass: float = ...,
    norm: str = "lambda",
    energies: int = 100,
    variance: float = 6.0,
) -> Tuple[F64, F64]: ...
def siwks_distance(vertices: F64, values: F64, knn: int = 20) -> Csc: ...
def geodesic(
    mesh: Any, sources: Sequence[int], time_factor: float = 1.0, boundary: str = "neumann", precision: str = "auto"
) -> F64: ...
def curvatures(mesh: Any) -> Dict[str, F64]: ...
def heat_field(mesh: Any) -> Dict[str, F64]: ...
def thickness(
    mesh: Any,
    method: str = "streamline",
    score: str = "drop",
    sides: str = "both",
    cap: float = 5.0,
    pial: Optional[Any] = None,
    white: Optional[Any] = None,
) -> Dict[str, Any]: ...
def thfs(
    mesh: Any,
    k: int = 50,
    steps: int = 25,
    t0: float = 0.0,
    dt_factor: float = 2.5,
    trajectories: str = "streamline",
    mass: str = "consistent",
    stiffness_scale: float = 1.0,
    vector: bool = False,
    progress: bool = False,
) -> Tuple[F64, F64, I64, Optional[F64]]: ...
def gm_mesh(
    pial: Any,
    white: Any,
    mask: Any = None,
    wall_tol: Optional[float] = None,
    faces: Optional[int] = None,
    max_volume: Optional[float] = 0.8,
    radius_edge: float = 1.2,
    rounds: int = 3,
    push: float = 0.5,
    escalate: int = 8,
    max_move: float = 2.0,
    time_limit: float = 1800.0,
    tetgen: Optional[str] = None,
    progress: bool = False,
) -> Tuple[Dict[str, Any], Dict[str, Any]]: ...
def subject(
    pial: str,
    white: str,
    outdir: str,
    eigenpairs: int = 50,
    thfs_steps: int = 25,
    siwks_energies: int = 100,
    landmarks: int = 200,
    method: str = "ppd",
    mask: Optional[str] = None,
    faces: Optional[int] = None,
    max_volume: Optional[float] = 0.8,
    tetgen: Optional[str] = None,
    progress: bool = False,
    mass: str = "consistent",
) -> Dict[str, Any]: ...
def ac_curves(mesh: Any, methods: List[str] = ..., n: int = 200, neighbours: Optional[int] = None) -> Dict[str, F64]: ...
def landmarks(
    mesh: Any,
    method: str = "ppd",
    n: int = 200,
    neighbours: Optional[int] = None,
    ppd_variant: str = "code",
    weight: str = "abs",
    normalize: Optional[bool] = None,
    direct: bool = False,
    geodesic: bool = False,
    wgp_weight: str = "curvature",
    drop: float = 1e-9,
    mass: str = "consistent",
) -> Dict[str, Any]: ...
def pca(x: F64) -> Tuple[F64, F64, F64, F64]: ...
def shape_feature(f: F64, mode: str = "pca_axes") -> F64: ...
def cross_validate(
    x: F64,
    y: Any,
    classifier: str = "svm",
    c: float = 1.0,
    gamma: Optional[float] = None,
    rounds: int = 100,
    standardize: bool = False,
    pca: Optional[int] = None,
    tune: bool = False,
    folds: int = 10,
    repeats: int = 10,
    seed: int = 0,
    stratified: bool = True,
) -> Dict[str, Any]: ...
def fit_scores(
    x: F64, y: Any, x_test: F64, classifier: str = "svm", c: float = 1.0, gamma: Optional[float] = None, rounds: int = 100
) -> F64: ...
def gp_cross_validate(
    x: F64,
    labels: List[Any],
    layers: Optional[str] = None,
    inducing: Optional[int] = None,
    epochs: Optional[int] = None,
    batch_size: Optional[int] = None,
    lr: Optional[float] = None,
    standardize: bool = True,
    predict_samples: Optional[int] = None,
    seed: int = 0,
    folds: int = 10,
    repeats: int = 1,
    cv_seed: int = 0,
    stratified: bool = True,
    split: Optional[str] = None,
    patience: Optional[int] = None,
) -> Dict[str, Any]: ...
def gp_train(
    x: F64,
    labels: List[Any],
    layers: Optional[str] = None,
    inducing: Optional[int] = None,
    epochs: Optional[int] = None,
    batch_size: Optional[int] = None,
    lr: Optional[float] = None,
    standardize: bool = True,
    seed: int = 0,
) -> str: ...
def gp_predict(model: str, x: F64, samples: int = 100, likelihood_samples: int = 16, seed: int = 0) -> Tuple[List[str], F64]: ...
def cohort_run(
    manifest: str,
    outdir: str,
    jobs: int = 1,
    eigenpairs: int = 50,
    thfs_steps: int = 25,
    siwks_energies: int = 100,
    landmarks: int = 200,
    method: str = "ppd",
    faces: Optional[int] = None,
    max_volume: Optional[float] = 0.8,
    tetgen: Optional[str] = None,
    progress: bool = False,
) -> Dict[str, Any]: ...
def cohort_summary(manifest: str, outdir: str) -> Dict[str, Any]: ...
def cohort_classify(
    outdir: str,
    groups: List[str],
    features: List[str] = ...,
    landmarks: List[int] = ...,
    classifiers: List[str] = ...,
    mode: str = "pca_axes",
    folds: int = 10,
    repeats: int = 10,
    seed: int = 0,
    standardize: bool = False,
    pca: Optional[int] = None,
    tune: bool = False,
    pooling: str = "concat",
    field: Optional[str] = None,
    template: Optional[str] = None,
    template_mask: Optional[str] = None,
    resample: str = "barycentric",
    fwhm: float = 0.0,
    covariates: List[str] = ...,
    descriptors_at: str = "landmarks",
    annot: Optional[str] = None,
    layers: Optional[str] = None,
    inducing: Optional[int] = None,
    epochs: Optional[int] = None,
    batch_size: Optional[int] = None,
    lr: Optional[float] = None,
    predict_samples: Optional[int] = None,
) -> Dict[str, Any]: ...
def cohort_features(
    outdir: str,
    groups: List[str],
    features: List[str] = ...,
    landmarks: List[int] = ...,
    mode: str = "pca_axes",
    field: Optional[str] = None,
    template: Optional[str] = None,
    template_mask: Optional[str] = None,
    resample: str = "barycentric",
    fwhm: float = 0.0,
    descriptors_at: str = "landmarks",
    annot: Optional[str] = None,
) -> Dict[str, Any]: ...
def cohort_stats(
    outdir: str,
    groups: List[str],
    feature: str = "thickness",
    field: Optional[str] = None,
    covariates: List[str] = ...,
    template: Optional[str] = None,
    template_mask: Optional[str] = None,
    resample: str = "barycentric",
    fwhm: float = 0.0,
    permutations: int = 5000,
    seed: int = 0,
    cluster_threshold: float = 0.001,
    tfce_extent: str = "area",
    tfce_h: float = 2.0,
    tfce_e: float = 1.0,
    tfce_steps: int = 100,
    blocks: Optional[str] = None,
    output: Optional[str] = None,
    annot: Optional[str] = None,
    column: int = 0,
) -> Dict[str, Any]: ...
def cohort_manifest(
    subjects_dir: str,
    output: str,
    subjects: Optional[List[str]] = None,
    hemi: str = "lh",
    labels: Optional[str] = None,
) -> List[Tuple[str, str]]: ...
def simulate_cohort(
    pial: str,
    white: str,
    outdir: str,
    groups: List[str] = ...,
    per_group: int = 20,
    effect: float = 0.3,
    seed: int = 0,
    sphere: Optional[str] = None,
    hemi: str = "lh",
    keep: Tuple[float, float] = ...,
) -> str: ...
def render(
    mesh: Any,
    values: Optional[F64] = None,
    field_name: Optional[str] = None,
    units: Optional[str] = None,
    landmarks: Optional[List[int]] = None,
    view: Optional[str] = None,
    camera: Optional[Tuple[float, float]] = None,
    cut: Optional[Tuple[Tuple[float, float, float], Tuple[float, float, float]]] = None,
    section_only: bool = False,
    colormap: str = "viridis",
    range: Optional[Tuple[float, float]] = None,
    size: Tuple[int, int] = (1600, 1200),
    output: Optional[str] = None,
) -> NDArray[np.uint8]: ...
def view(mesh: Any, output: str, landmarks: Optional[List[int]] = None, title: Optional[str] = None) -> None: ...
