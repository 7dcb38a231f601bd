"""Whole cohorts in this process: run every subject of a manifest, summarize, classify, and
simulate a cohort with a known effect (the manifest and folders of docs/cohorts.md)."""

from __future__ import annotations

import os
from typing import Any, Dict, Optional, Sequence

from . import _core
from .mesh import PathLike

__all__ = ["cohort_run", "cohort_summary", "cohort_classify", "cohort_features", "simulate_cohort"]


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
    features: Sequence[str] = ("thfs",),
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
) -> Dict[str, Any]:
    """Classifies the finished subjects of a cohort folder by their ``label``: ``groups``
    names the positive group first (``["AD", "CU"]``; three or more: every pair). Features
    ``thfs``, ``thickness``, ``field``, ``siwks``, ``wks``, ``sihks``; classifiers
    ``linear-svm``, ``rbf-svm``, ``adaboost`` (empty: the thesis's per feature).

    Returns:
        the report of ``spdeshape cohort classify``: one row per feature, landmark count and
        classifier, with mean and std of ACC, SEN, SPE and AUC.
    """
    return _core.cohort_classify(
        os.fspath(outdir), list(groups), list(features), list(landmarks), list(classifiers), mode,
        folds, repeats, seed, standardize, pca, tune, pooling, field,
    )


def cohort_features(
    outdir: PathLike,
    groups: Sequence[str],
    *,
    features: Sequence[str] = ("siwks",),
    landmarks: Sequence[int] = (200,),
    mode: str = "pca_axes",
    field: Optional[str] = None,
) -> Dict[str, Any]:
    """The feature tables ``cohort_classify`` evaluates, for other learners: the finished
    subjects of ``groups`` (in the order of ``cohort.json``) by their features.

    Returns:
        ``{"ids": [...], "labels": [...], "tables": {"siwks_L200": array, ...}}``: each row's
        subject id and group, and one ``subjects × features`` float64 array per feature kind
        and landmark count.
    """
    return _core.cohort_features(
        os.fspath(outdir), list(groups), list(features), list(landmarks), mode, field
    )


def simulate_cohort(
    pial: PathLike,
    white: PathLike,
    outdir: PathLike,
    *,
    groups: Sequence[str] = ("AD", "CU"),
    per_group: int = 20,
    effect: float = 0.3,
    seed: int = 0,
) -> str:
    """Writes a simulated cohort of ``per_group`` subjects per group, smooth random
    deformations of a template pair, the first group thinned by ``effect`` in a region;
    returns the manifest's path."""
    return os.fspath(
        _core.simulate_cohort(
            os.fspath(pial), os.fspath(white), os.fspath(outdir), list(groups), per_group, effect, seed
        )
    )
