"""Landmarks, PCA, cross-validation and the scikit-learn transformer."""

import numpy as np
import pytest
from sklearn.model_selection import cross_val_score
from sklearn.pipeline import make_pipeline
from sklearn.svm import SVC

import spdeshape as sd


def test_landmarks_are_distinct_ordered_and_deterministic(cow):
    a = sd.landmarks(cow, "ppd", 30)
    lm, var = a["landmarks"], a["variances"]
    assert lm.shape == (30,) and len(set(lm.tolist())) == 30
    assert lm.min() >= 0 and lm.max() < cow.n_vertices
    assert np.all(np.diff(var) <= 1e-12 * var[0])
    # the chosen vertex has no variance left
    assert np.all(a["residual"][lm] <= 1e-8 * var[0])
    b = sd.landmarks(cow, "ppd", 30)
    np.testing.assert_array_equal(lm, b["landmarks"])
    s = sd.landmarks(cow, "saliency", 10)
    assert s["saliency"].shape == (cow.n_vertices,)
    top = np.argsort(-s["saliency"], kind="stable")
    assert s["saliency"][s["landmarks"]].min() >= s["saliency"][top[40]]
    with pytest.raises(sd.ParameterError, match="ppd"):
        sd.landmarks(cow, "nope", 5)


def test_landmarks_on_a_point_cloud(data):
    pts = sd.read(data / "cgal" / "kitten.xyz")
    assert pts.kind == "points"
    r = sd.landmarks(pts, "rbf", 12)
    assert len(set(r["landmarks"].tolist())) == 12


def test_pca_matches_numpy_svd():
    rng = np.random.default_rng(1)
    x = rng.normal(size=(200, 3)) @ np.diag([5.0, 2.0, 0.5]) + [1, 2, 3]
    mean, axes, var, ratio = sd.pca(x)
    np.testing.assert_allclose(mean, x.mean(axis=0), rtol=1e-12)
    s = np.linalg.svd(x - x.mean(axis=0), compute_uv=False)
    np.testing.assert_allclose(var, s**2 / (len(x) - 1), rtol=1e-10)
    assert abs(ratio.sum() - 1) < 1e-12
    np.testing.assert_allclose(axes.T @ axes, np.eye(3), atol=1e-12)


def blobs(n, shift, seed):
    rng = np.random.default_rng(seed)
    x = np.vstack([rng.normal(size=(n, 5)), rng.normal(size=(n, 5)) + shift])
    y = np.r_[np.zeros(n, bool), np.ones(n, bool)]
    return x, y


def test_cross_validation_separates_blobs_and_is_seeded():
    x, y = blobs(40, 4.0, 0)
    r = sd.cross_validate(x, y, folds=5, repeats=3, seed=7)
    assert r["mean"]["acc"] > 0.95 and r["mean"]["auc"] > 0.98
    assert len(r["repeats"]) == 3
    assert r["pooled"]["tp"] + r["pooled"]["fn"] == 3 * 40
    again = sd.cross_validate(x, y, folds=5, repeats=3, seed=7)
    assert again["repeats"][0]["scores"] == r["repeats"][0]["scores"]
    ada = sd.cross_validate(x, y, classifier="adaboost", rounds=20, folds=5, repeats=1)
    assert ada["mean"]["acc"] > 0.9
    # labels that carry nothing give chance
    x0, _ = blobs(40, 0.0, 1)
    y0 = np.random.default_rng(2).permutation(y)
    assert sd.cross_validate(x0, y0, folds=5, repeats=5)["mean"]["acc"] < 0.75
    with pytest.raises(sd.ParameterError, match="labels"):
        sd.cross_validate(x, y[:-1])


def test_fit_scores_sign_follows_the_class():
    x, y = blobs(30, 5.0, 3)
    xt, yt = blobs(10, 5.0, 4)
    s = sd.fit_scores(x, y, xt)
    assert ((s > 0) == yt).mean() >= 0.95


def test_shape_feature_is_invariant_to_landmark_order():
    rng = np.random.default_rng(5)
    f = rng.normal(size=(12, 4))
    a = sd.shape_feature(f)
    b = sd.shape_feature(f[rng.permutation(12)])
    np.testing.assert_allclose(a, b, atol=1e-12)
    assert sd.shape_feature(f, "concat").shape == (48,)


def deformed(mesh, seed):
    """A rigid motion, a scale and a small smooth bend of a mesh."""
    rng = np.random.default_rng(seed)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    v = mesh.vertices - mesh.vertices.mean(axis=0)
    v = v * (1 + 0.05 * np.sin(v[:, [1]] * 2 + seed))
    return sd.Mesh(rng.uniform(0.5, 2.0) * v @ q + rng.normal(size=3), faces=mesh.faces)


def test_the_transformer_in_a_scikit_learn_pipeline(data):
    a = sd.read(data / "cgal" / "cow.off")
    b = sd.read(data / "cgal" / "blobby.off")
    meshes = [deformed(a, s) for s in range(6)] + [deformed(b, s) for s in range(6)]
    y = np.r_[np.zeros(6), np.ones(6)]
    t = sd.ShapeDescriptor(k=20, n_landmarks=8, energies=16)
    x = t.fit_transform(meshes)
    assert x.shape == (12, 16 * 7)  # 7 = landmarks - 1 principal axes of 16 energies
    # the descriptor is invariant to rigid motion and scale: same shape, same row
    np.testing.assert_allclose(
        t.transform([a])[0], t.transform([sd.Mesh(3 * a.vertices + 1, faces=a.faces)])[0], atol=1e-6
    )
    pipe = make_pipeline(sd.ShapeDescriptor(k=20, n_landmarks=8, energies=16), SVC(kernel="linear"))
    scores = cross_val_score(pipe, np.array(meshes, dtype=object), y, cv=3)
    assert scores.mean() == 1.0
    assert pipe.get_params()["shapedescriptor__k"] == 20


def test_deep_gp_cross_validation_training_and_prediction():
    # Two Gaussian blobs in 5 dimensions and a third class far from both: a GP separates them.
    rng = np.random.default_rng(3)
    centres = np.array([[0.0] * 5, [3.0] + [0.0] * 4, [0.0, 3.0, 0.0, 0.0, 0.0]])
    y = np.repeat(["a", "b", "c"], 20)
    x = centres[np.repeat([0, 1, 2], 20)] + 0.5 * rng.standard_normal((60, 5))
    r = sd.gp_cross_validate(x, y, layers="rbf", inducing=12, epochs=60, batch_size=30, lr=0.05, folds=3, predict_samples=10)
    assert r["labels"] == ["a", "b", "c"] and r["classes"] == 3
    assert r["mean"]["acc"] > 0.85, r["mean"]
    assert r["mean"]["auc"] > 0.9, r["mean"]
    assert sum(map(sum, r["pooled_matrix"])) == 60
    # Two classes: SEN/SPE with the first class positive, and the same CV as cross_validate.
    two = y != "c"
    r2 = sd.gp_cross_validate(x[two], y[two], layers="rbf", inducing=12, epochs=60, batch_size=30, lr=0.05, folds=4, predict_samples=10)
    assert r2["mean"]["recall"] == [r2["mean"]["sen"], r2["mean"]["spe"]]
    # The thesis's split protocol (80/10/10: 10 folds, training stopped on the next fold).
    r3 = sd.gp_cross_validate(x, y, layers="rbf", inducing=12, epochs=60, batch_size=30, lr=0.05, split="80/10/10", patience=5, predict_samples=10)
    assert sum(map(sum, r3["pooled_matrix"])) == 60
    assert r3["estimator"]["training"]["patience"] == 5
    assert r3["mean"]["acc"] > 0.85, r3["mean"]
    with pytest.raises(sd.ParameterError):
        sd.gp_cross_validate(x, y, split="90/5")
    model = sd.gp_train(x, y, layers="rbf", inducing=12, epochs=60, batch_size=30, lr=0.05)
    labels, probs = sd.gp_predict(model, x, samples=10)
    assert probs.shape == (60, 3)
    assert np.allclose(probs.sum(axis=1), 1.0)
    assert np.mean(np.array(labels) == y) > 0.9
    with pytest.raises(sd.ParameterError):
        sd.gp_predict("{}", x)
