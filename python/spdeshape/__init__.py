"""spdeshape: shape analysis by PDEs on meshes, numpy in and numpy out.

Laplace-Beltrami spectra, heat and wave kernel signatures, heat-method geodesics, cortical
thickness from a heat field, tHFS, GP landmarks, classifiers and the whole subject pipeline,
on triangle surfaces, tetrahedral volumes and point clouds. The work is done by the Rust
crates of spdeshape (the GIL is released while it runs); the reference is docs/python.md.

    >>> import spdeshape as sd
    >>> mesh = sd.read("lh.pial")
    >>> evals, evecs = sd.eigenpairs(mesh, 50)
    >>> values, energies = sd.siwks(evals, evecs, dim=2)
"""

from ._core import __version__
from .analysis import (
    ac_curves,
    curvatures,
    eigenpairs,
    geodesic,
    gm_mesh,
    heat_field,
    hks,
    landmarks,
    operators,
    sihks,
    siwks,
    siwks_distance,
    subject,
    thfs,
    thickness,
    wks,
)
from .cohort import (
    cohort_classify,
    cohort_features,
    cohort_manifest,
    cohort_run,
    cohort_stats,
    cohort_summary,
    simulate_cohort,
)
from .errors import Error, FileError, MeshError, MeshingError, ParameterError, SolverError
from .learn import (
    ShapeDescriptor,
    cross_validate,
    fit_scores,
    gp_cross_validate,
    gp_predict,
    gp_train,
    pca,
    shape_feature,
)
from .picture import render, view
from .shapes import shapes_classify, shapes_run
from .mesh import (
    Mesh,
    from_gifti,
    from_lapy,
    from_trimesh,
    info,
    read,
    repair,
    set_max_memory,
    to_gifti,
    to_lapy,
    to_trimesh,
    write,
    write_fields,
)

from . import analysis as _analysis
from . import cohort as _cohort
from . import errors as _errors
from . import learn as _learn
from . import mesh as _mesh
from . import picture as _picture
from . import shapes as _shapes

__all__ = ["__version__", *_mesh.__all__, *_analysis.__all__, *_learn.__all__, *_cohort.__all__, *_picture.__all__, *_shapes.__all__, *_errors.__all__]
