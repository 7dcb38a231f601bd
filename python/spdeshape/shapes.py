"""Shape collections in this process: run every shape of a collection manifest (columns
``id``, ``mesh``, ``label``) and classify every pair of labels (docs/shapes.md)."""

from __future__ import annotations

import os
from typing import Any, Dict, Optional, Sequence

from . import _core
from .mesh import PathLike

__all__ = ["shapes_run", "shapes_classify"]


def shapes_run(
    manifest: PathLike,
    outdir: PathLike,
    *,
    jobs: int = 1,
    eigenpairs: Optional[int] = None,
    energies: Optional[int] = None,
    landmarks: Optional[int] = None,
    method: Optional[str] = None,
    neighbours: Optional[int] = None,
    points: Optional[int] = None,
    seed: Optional[int] = None,
    progress: bool = False,
) -> Dict[str, Any]:
    """Runs the one-shape pipeline (spectrum, SIWKS, WKS, SIHKS, landmarks and saliency, a
    point sample) for every row of the manifest into ``outdir/shapes/ID``, ``jobs`` at a
    time, as ``spdeshape shapes run``; done shapes are skipped, a failing shape is recorded
    and the others go on. ``None`` settings are the library's defaults (30 eigenpairs, 100
    energies, 250 landmarks by ``ppd``, 1024 points, seed 0).

    Returns:
        the collection summary (also ``outdir/shapes.json``): every shape's status, seconds,
        error, kind and vertex count. With every shape done, ``outdir/labels.txt`` and
        ``outdir/points.npy`` are written for ``spdeshape gp cv --model nn-gp``.
    """
    f = os.fspath
    return _core.shapes_run(
        f(manifest), f(outdir), jobs, eigenpairs, energies, landmarks, method, neighbours,
        points, seed, progress,
    )


def shapes_classify(
    dir: PathLike,
    *,
    features: Sequence[str] = ("siwks",),
    landmarks: Optional[Sequence[int]] = None,
    classifiers: Sequence[str] = ("svm",),
    mode: str = "pca_axes",
    pairs: str = "all",
    split: Optional[str] = None,
    folds: int = 10,
    repeats: int = 10,
    seed: int = 0,
    standardize: bool = True,
    pca: Optional[int] = None,
    tune: bool = False,
    layers: Optional[Sequence[str]] = None,
    inducing: Optional[int] = None,
    epochs: Optional[int] = None,
    batch_size: Optional[int] = None,
    lr: Optional[float] = None,
    patience: Optional[int] = None,
    predict_samples: Optional[int] = None,
) -> Dict[str, Any]:
    """Classifies a collection folder written by ``shapes_run``, as ``spdeshape shapes
    classify``: for every feature (``siwks``, ``wks``, ``sihks``, ``eigenvalues``: the
    trivial baseline), landmark count (``None``: 50 and 100) and classifier, every pair of
    labels (``pairs="all"``, with the mean row, or ``"A:B,C:D"``) by repeated k-fold CV, or
    by the thesis's split ``split="90/5/5"`` (validation folds stop GP training early).
    ``layers`` lists the GP architectures of ``"dgp"`` (each its own rows, as Table 8).

    Returns:
        the report: ``rows`` (features, landmarks, recipe, positive, negative, n, acc, sen,
        spe, auc as (mean, std), pooled confusion, roc), ``excluded`` and ``settings``.
    """
    return _core.shapes_classify(
        os.fspath(dir), list(features), None if landmarks is None else list(landmarks),
        list(classifiers), mode, pairs, split, folds, repeats, seed, standardize, pca, tune,
        None if layers is None else list(layers), inducing, epochs, batch_size, lr, patience,
        predict_samples,
    )
