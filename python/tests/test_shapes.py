"""shapes_run and shapes_classify on a small collection of real meshes (tests/data/cgal,
CC0): two classes, each instance its template turned, scaled and jittered."""

import numpy as np
import pytest

import spdeshape as sd
from conftest import DATA


def collection(tmp_path, per=5):
    rng = np.random.default_rng(3)
    lines = ["id\tmesh\tlabel"]
    for name in ["blobby", "cow"]:
        mesh = sd.read(DATA / "cgal" / f"{name}.off")
        for i in range(per):
            q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
            v = mesh.vertices @ q.T * np.exp(rng.uniform(-0.5, 0.5))
            v += rng.normal(scale=1e-3 * np.ptp(v), size=v.shape)
            path = tmp_path / f"{name}{i}.ply"
            sd.write(path, sd.Mesh(v, faces=mesh.faces))
            lines.append(f"{name}{i}\t{path.name}\t{name}")
    manifest = tmp_path / "shapes.tsv"
    manifest.write_text("\n".join(lines) + "\n")
    return manifest


def test_a_collection_runs_and_every_pair_is_classified(tmp_path):
    manifest = collection(tmp_path)
    out = tmp_path / "run"
    s = sd.shapes_run(manifest, out, jobs=2, eigenpairs=20, energies=30, landmarks=20, points=32)
    assert [r["status"] for r in s["rows"]] == ["done"] * 10
    assert s["rows"][0]["kind"] == "triangle surface"
    assert (out / "labels.txt").read_text().split() == ["blobby"] * 5 + ["cow"] * 5
    assert (out / "points.npy").exists()
    r = sd.shapes_classify(out, features=["siwks", "eigenvalues"], landmarks=[10], folds=5, repeats=2)
    rows = r["rows"]
    assert [(x["features"], x["positive"], x["negative"]) for x in rows] == [
        ("siwks", "blobby", "cow"), ("eigenvalues", "blobby", "cow")]
    assert all(x["n"] == 10 for x in rows)
    # Two different templates: SIWKS at the landmarks separate them.
    assert rows[0]["acc"][0] >= 0.9, rows[0]["acc"]
    assert r["settings"]["protocol"] == "k-fold"
    g = sd.shapes_classify(out, landmarks=[10], classifiers=["dgp"], layers=["gac", "rbf"],
                           epochs=20, inducing=6, split="60/20/20", repeats=1, mode="concat")
    assert len(g["rows"]) == 2 and g["settings"]["validation_folds"] == 1
    assert "layers rbf" in g["rows"][1]["recipe"]
    with pytest.raises(sd.ParameterError, match="summing to 100"):
        sd.shapes_classify(out, split="90/5/6")
    with pytest.raises(sd.Error, match="A:B"):
        sd.shapes_classify(out, pairs="blobby")
