"""Learning on shape features: PCA, per-shape features, classifiers, cross-validation, and a
scikit-learn transformer that turns meshes into feature vectors."""

from __future__ import annotations

from typing import Any, Dict, Iterable, List, Optional, Tuple

import numpy as np

from . import _core
from .analysis import eigenpairs, hks, landmarks, sihks, siwks, wks
from .errors import ParameterError
from .mesh import Mesh

__all__ = [
    "pca", "shape_feature", "cross_validate", "fit_scores", "gp_cross_validate", "gp_train", "gp_predict",
    "ShapeDescriptor",
]


def _x(x: Any) -> np.ndarray:
    a = np.ascontiguousarray(x, dtype=np.float64)
    if a.ndim != 2:
        raise ParameterError(f"x must be 2-D (samples, features), got shape {a.shape}")
    return a


def pca(x: Any) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Exact PCA (thin SVD) of the rows of ``x (n, p)``.

    Returns:
        ``mean (p,)``, ``axes (p, r)`` (orthonormal columns, decreasing variance),
        ``explained_variance (r,)`` (``σ² / (n - 1)``) and ``explained_ratio (r,)``.
    """
    return _core.pca(_x(x))


def shape_feature(f: Any, mode: str = "pca_axes") -> np.ndarray:
    """One shape's vector from its ``(landmarks, descriptor)`` matrix: ``"pca_axes"``
    (principal axes, sign-fixed, flattened; invariant to landmark order), ``"pca_cov"``
    (the covariance's upper triangle, off-diagonals times √2) or ``"concat"``."""
    return _core.shape_feature(_x(f), mode)


def cross_validate(
    x: Any,
    y: Any,
    classifier: str = "svm",
    *,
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
) -> Dict[str, Any]:
    """Repeated stratified k-fold cross-validation of a binary classifier
    (``"svm"`` (linear), ``"svm-rbf"``, ``"adaboost"`` or ``"adaboost-error"`` with decision
    stumps: the names of ``spdeshape cohort classify --classifier``); every fitted
    step (standardization, PCA, tuning of C/γ or the rounds by inner CV) is fitted inside
    the training folds. ``y`` true (or 1) marks the positive class.

    Returns:
        the report: ``mean`` and ``std`` of ``acc``, ``sen``, ``spe``, ``auc`` over the
        repetitions, each repetition's confusion and out-of-fold ``scores``, the ``pooled``
        confusion matrix.
    """
    return _core.cross_validate(
        _x(x), np.asarray(y), classifier, c, gamma, rounds, standardize, pca, tune, folds, repeats, seed, stratified
    )


def gp_cross_validate(
    x: Any,
    labels: Any,
    *,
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
) -> Dict[str, Any]:
    """k-fold cross-validation of a deep-GP classifier (``spdeshape gp cv``), or with
    ``split="90/5/5"`` the thesis's train/validation/test protocol whose validation rows stop
    training after ``patience`` epochs without improvement (docs/shapes.md), in the same
    cross-validation as ``cross_validate`` and ``cohort_classify``: ``layers`` as
    ``"gac"`` (the thesis's 1GAC) or ``"gac:10,rbf"``; ``None`` takes the library's default,
    as the command line's. ``labels`` are any values, one per row; classes are their sorted
    names (numerically when all are numbers).

    Returns:
        the report: ``mean`` and ``std`` of ``acc``, ``recall``, ``auc`` (and ``sen``,
        ``spe`` with two classes, the first class positive), ``pooled_matrix``, each
        repetition's confusion and out-of-fold scores, the class ``labels``.
    """
    return _core.gp_cross_validate(
        _x(x), list(labels), layers, inducing, epochs, batch_size, lr, standardize, predict_samples,
        seed, folds, repeats, cv_seed, stratified, split, patience,
    )


def gp_train(
    x: Any,
    labels: Any,
    *,
    layers: Optional[str] = None,
    inducing: Optional[int] = None,
    epochs: Optional[int] = None,
    batch_size: Optional[int] = None,
    lr: Optional[float] = None,
    standardize: bool = True,
    seed: int = 0,
) -> str:
    """Trains a deep-GP classifier (``spdeshape gp train``) and returns the model file's
    JSON text, which ``gp_predict`` and ``spdeshape gp predict`` read."""
    return _core.gp_train(_x(x), list(labels), layers, inducing, epochs, batch_size, lr, standardize, seed)


def gp_predict(
    model: str, x: Any, *, samples: int = 100, likelihood_samples: int = 16, seed: int = 0
) -> Tuple[List[str], np.ndarray]:
    """Each row's predicted label and the ``(n, classes)`` class probabilities of a model
    from ``gp_train`` (``spdeshape gp predict``)."""
    return _core.gp_predict(model, _x(x), samples, likelihood_samples, seed)


def fit_scores(
    x: Any,
    y: Any,
    x_test: Any,
    classifier: str = "svm",
    *,
    c: float = 1.0,
    gamma: Optional[float] = None,
    rounds: int = 100,
) -> np.ndarray:
    """Fits the classifier on ``(x, y)`` and returns the decision scores of ``x_test``
    (``(m,)``, positive for the positive class)."""
    return _core.fit_scores(_x(x), np.asarray(y), _x(x_test), classifier, c, gamma, rounds)


try:  # scikit-learn's parameter handling and fit_transform when it is installed
    from sklearn.base import BaseEstimator as _Base
    from sklearn.base import TransformerMixin as _Mixin
except ImportError:  # pragma: no cover - the transformer works without it

    class _Base:  # type: ignore[no-redef]
        pass

    class _Mixin:  # type: ignore[no-redef]
        def fit_transform(self, X: Any, y: Any = None) -> np.ndarray:
            return self.fit(X, y).transform(X)  # type: ignore[attr-defined]


class ShapeDescriptor(_Base, _Mixin):  # type: ignore[misc]
    """A scikit-learn transformer from meshes to feature vectors (docs/math.md §11):
    for each mesh, the ``k`` smallest eigenpairs, a spectral ``descriptor`` per vertex
    (``"siwks"``, ``"wks"``, ``"hks"`` or ``"sihks"``), ``n_landmarks`` landmarks by
    ``landmark_method``, and the ``feature`` (``"pca_axes"``, ``"pca_cov"``, ``"concat"``) of
    the descriptor rows at the landmarks.

    ``fit`` learns nothing (every mesh is described on its own), so the transformer can sit
    in a ``Pipeline`` before a classifier and be cross-validated without leakage.
    ``transform(meshes)`` returns ``(len(meshes), d)``.
    """

    def __init__(
        self,
        descriptor: str = "siwks",
        k: int = 50,
        n_landmarks: int = 20,
        landmark_method: str = "ppd",
        feature: str = "pca_axes",
        energies: int = 100,
    ) -> None:
        self.descriptor = descriptor
        self.k = k
        self.n_landmarks = n_landmarks
        self.landmark_method = landmark_method
        self.feature = feature
        self.energies = energies

    def fit(self, X: Iterable[Mesh], y: Any = None) -> "ShapeDescriptor":
        if self.descriptor not in ("siwks", "wks", "hks", "sihks"):
            raise ParameterError(f"descriptor {self.descriptor!r} is not siwks, wks, hks or sihks")
        return self

    def _describe(self, m: Mesh) -> np.ndarray:
        if not isinstance(m, Mesh):
            raise ParameterError(f"ShapeDescriptor transforms spdeshape.Mesh objects, not {type(m).__name__}")
        evals, evecs = eigenpairs(m, self.k)
        if self.descriptor == "siwks":
            values, _ = siwks(evals, evecs, dim=m.dim, energies=self.energies)
        elif self.descriptor == "wks":
            values, _ = wks(evals, evecs, energies=self.energies)
        elif self.descriptor == "hks":
            values, _ = hks(evals, evecs, times=self.energies)
        else:
            values, _ = sihks(evals, evecs)
        lm = landmarks(m, self.landmark_method, self.n_landmarks)["landmarks"]
        return shape_feature(values[lm], self.feature)

    def transform(self, X: Iterable[Mesh]) -> np.ndarray:
        self.fit(X)
        rows: List[np.ndarray] = [self._describe(m) for m in X]
        if not rows:
            raise ParameterError("transform needs at least one mesh")
        d = {r.shape[0] for r in rows}
        if len(d) != 1:
            raise ParameterError(f"the meshes gave feature vectors of different lengths {sorted(d)}")
        return np.vstack(rows)
