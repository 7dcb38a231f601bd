"""Whole cohorts in this process: run every subject of a manifest, summarize, classify, and
simulate a cohort with a known effect (the manifest and folders of docs/cohorts.md)."""

from __future__ import annotations

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple

from . import _core
from .mesh import PathLike

__all__ = [
    "cohort_run", "cohort_summary", "cohort_classify", "cohort_features", "cohort_manifest",
    "cohort_stats", "simulate_cohort",
]


def cohort_run(
    manifest: PathLike,
    outdir: PathLike,
    *,
    jobs: int = 1,
    eigenpairs: int = 50,
    thfs_steps: int = 25,
    siwks_energies: int = 100,
    landmarks: int = 200,
    method: str = "ppd",
    faces: Optional[int] = None,
    max_volume: Optional[float] = 0.8,
    tetgen: Optional[PathLike] = None,
    progress: bool = False,
) -> Dict[str, Any]:
    """Runs the subject pipeline for every row of the manifest into ``outdir/subjects/ID``,
    ``jobs`` subjects at a time, in this process; finished subjects are skipped, a failing
    subject is recorded and the others go on.

    Returns:
        the cohort summary (also ``outdir/cohort.json``): every subject's status, seconds,
        error and QC figures.
    """
    f = os.fspath
    return _core.cohort_run(
        f(manifest), f(outdir), jobs, eigenpairs, thfs_steps, siwks_energies, landmarks, method,
        faces, max_volume, None if tetgen is None else f(tetgen), progress,
    )


def cohort_summary(manifest: PathLike, outdir: PathLike) -> Dict[str, Any]:
    """The cohort summary of a cohort folder, as ``cohort_run`` returns it."""
    return _core.cohort_summary(os.fspath(manifest), os.fspath(outdir))


def cohort_classify(
    outdir: PathLike,
    groups: Sequence[str],
    *,
    features: Sequence[str] = ("siwks",),
    landmarks: Sequence[int] = (200,),
    classifiers: Sequence[str] = (),
    mode: str = "pca_axes",
    folds: int = 10,
    repeats: int = 10,
    seed: int = 0,
    standardize: bool = False,
    pca: Optional[int] = None,
    tune: bool = False,
    pooling: str = "concat",
    field: Optional[str] = None,
    template: Optional[PathLike] = None,
    template_mask: Optional[PathLike] = None,
    resample: str = "barycentric",
    fwhm: float = 0.0,
    covariates: Sequence[str] = (),
    descriptors_at: str = "landmarks",
    annot: Optional[PathLike] = None,
    layers: Optional[str] = None,
    inducing: Optional[int] = None,
    epochs: Optional[int] = None,
    batch_size: Optional[int] = None,
    lr: Optional[float] = None,
    predict_samples: Optional[int] = None,
) -> Dict[str, Any]:
    """Classifies the finished subjects of a cohort folder by their ``label``: ``groups``
    names the positive group first (``["AD", "CU"]``; three or more: every pair). Features
    ``thfs``, ``thickness``, ``field``, ``siwks``, ``wks``, ``sihks``; classifiers
    ``svm``, ``svm-rbf``, ``adaboost``, ``adaboost-error``, ``dgp`` (empty: the thesis's per
    feature), the names of ``spdeshape cohort classify --classifier``. ``dgp`` is the deep GP
    of ``layers`` (``"gac"``, ``"gac:10,rbf"``, ...), ``inducing``, ``epochs``, ``batch_size``,
    ``lr`` and ``predict_samples``; ``None`` takes the library's default (as the CLI's).

    Per-vertex features (``thickness``, ``field``) of subjects with their own meshes are
    resampled through each subject's ``sphere`` onto ``template`` (a sphere file with
    ``template_mask`` for its cortex, or a FreeSurfer subject folder such as
    ``$SUBJECTS_DIR/fsaverage``) by ``resample`` (``"barycentric"`` or ``"nearest"``) and
    smoothed there at ``fwhm`` mm; without a template every subject must have the same vertex
    count. ``covariates`` (manifest columns) are regressed out of the features inside each
    training fold. ``descriptors_at="template"`` samples ``siwks``, ``wks`` and ``sihks`` at
    ``landmarks`` template vertices (the same places in every subject) instead of each
    subject's own landmarks. ``features=["regions"]`` with ``annot`` (an annotation on the
    template) gives the mean thickness per region (FreeSurfer's aparcstats).

    Returns:
        the report of ``spdeshape cohort classify``: one row per feature, landmark count and
        classifier, with mean and std of ACC, SEN, SPE and AUC.
    """
    return _core.cohort_classify(
        os.fspath(outdir), list(groups), list(features), list(landmarks), list(classifiers), mode,
        folds, repeats, seed, standardize, pca, tune, pooling, field,
        _path(template), _path(template_mask), resample, fwhm, list(covariates), descriptors_at,
        _path(annot), layers, inducing, epochs, batch_size, lr, predict_samples,
    )


def cohort_features(
    outdir: PathLike,
    groups: Sequence[str],
    *,
    features: Sequence[str] = ("siwks",),
    landmarks: Sequence[int] = (200,),
    mode: str = "pca_axes",
    field: Optional[str] = None,
    template: Optional[PathLike] = None,
    template_mask: Optional[PathLike] = None,
    resample: str = "barycentric",
    fwhm: float = 0.0,
    descriptors_at: str = "landmarks",
    annot: Optional[PathLike] = None,
) -> Dict[str, Any]:
    """The feature tables ``cohort_classify`` evaluates, for other learners: the finished
    subjects of ``groups`` (in the order of ``cohort.json``) by their features, per-vertex
    ones on ``template`` as in ``cohort_classify``.

    Returns:
        ``{"ids": [...], "labels": [...], "tables": {"siwks_L200": array, ...},
        "vertices": {"thickness_L0": [...], ...}, "pairing": str}``: each row's subject id
        and group, one ``subjects × features`` float64 array per feature kind and landmark
        count, for per-vertex tables the template vertex of each column (the medial wall and
        vertices NaN in some subject are left out), and how vertices were put in
        correspondence.
    """
    return _core.cohort_features(
        os.fspath(outdir), list(groups), list(features), list(landmarks), mode, field,
        _path(template), _path(template_mask), resample, fwhm, descriptors_at, _path(annot),
    )


def cohort_manifest(
    subjects_dir: PathLike,
    output: PathLike,
    *,
    subjects: Optional[Sequence[str]] = None,
    hemi: str = "lh",
    labels: Optional[PathLike] = None,
) -> List[Tuple[str, str]]:
    """Writes a cohort manifest (for ``cohort_run``) from a FreeSurfer ``SUBJECTS_DIR``:
    per subject and hemisphere (``"lh"``, ``"rh"`` or ``"both"``) its ``surf/?h.pial``,
    ``?h.white``, ``?h.sphere.reg`` and ``label/?h.cortex.label``, with the ``label`` and
    covariate columns of ``labels`` (a TSV with ``id`` and ``label``).

    Returns:
        the subject folders left out (no labels row, or a template such as fsaverage), as
        ``(id, reason)`` pairs.
    """
    return _core.cohort_manifest(
        os.fspath(subjects_dir), os.fspath(output),
        None if subjects is None else list(subjects), hemi, _path(labels),
    )


def cohort_stats(
    outdir: PathLike,
    groups: Sequence[str],
    *,
    feature: str = "thickness",
    field: Optional[str] = None,
    covariates: Sequence[str] = (),
    template: Optional[PathLike] = None,
    template_mask: Optional[PathLike] = None,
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
    output: Optional[PathLike] = None,
    annot: Optional[PathLike] = None,
    column: int = 0,
) -> Dict[str, Any]:
    """Where the groups differ (``spdeshape cohort stats``): a GLM at every template vertex
    (the feature against an intercept, ``covariates`` and the group contrast, the first of
    ``groups`` minus the second) with Freedman-Lane permutation inference.

    Returns:
        ``t``, ``p``, ``p_fwe`` (max-|t| FWE), ``tfce``, ``tfce_p_fwe``, ``d`` (Cohen's d):
        arrays over the template's vertices (lh then rh), NaN off the analysis;
        ``clusters`` at the two-sided ``cluster_threshold``, ``df``, ``permutations``,
        ``exhaustive``, ``cluster_t``, ``tfce_dh`` (the integration step), ``maxima`` (per
        permutation: max |t|, max |TFCE|, max cluster mass), ``columns``, ``pairing``. With
        ``output`` the command's files are written too.
    """
    return _core.cohort_stats(
        os.fspath(outdir), list(groups), feature, field, list(covariates), _path(template),
        _path(template_mask), resample, fwhm, permutations, seed, cluster_threshold,
        tfce_extent, tfce_h, tfce_e, tfce_steps, blocks, _path(output), _path(annot), column,
    )


def _path(p: Optional[PathLike]) -> Optional[str]:
    return None if p is None else os.fspath(p)


def simulate_cohort(
    pial: PathLike,
    white: PathLike,
    outdir: PathLike,
    *,
    groups: Sequence[str] = ("AD", "CU"),
    per_group: int = 20,
    effect: float = 0.3,
    seed: int = 0,
    sphere: Optional[PathLike] = None,
    hemi: str = "lh",
    keep: Tuple[float, float] = (0.6, 0.9),
) -> str:
    """Writes a simulated cohort of ``per_group`` subjects per group, smooth random
    deformations of a template pair, the first group thinned by ``effect`` in a region;
    returns the manifest's path.

    With ``sphere`` (the template's registered sphere) every subject is re-triangulated to a
    fraction in ``keep`` of the template's triangles, its vertices in an order of its own,
    and written as a FreeSurfer subject under ``outdir/subjects`` (``surf/{hemi}.pial``,
    ``.white``, ``.sphere.reg``, ``label/{hemi}.cortex.label``), with the template folder
    ``outdir/template``; the labels table's path (``outdir/labels.tsv``) is returned, for
    ``cohort_manifest``."""
    return os.fspath(
        _core.simulate_cohort(
            os.fspath(pial), os.fspath(white), os.fspath(outdir), list(groups), per_group, effect, seed,
            _path(sphere), hemi, tuple(keep),
        )
    )
