"""Gray-matter meshing, heat field, thickness against FreeSurfer, tHFS and the subject
pipeline, on the fsaverage5 hemisphere (TetGen needed)."""

import json
import os

import numpy as np
import pytest

import spdeshape as sd
from conftest import needs_tetgen

pytestmark = needs_tetgen


@pytest.fixture(scope="module")
def gray_matter(data):
    d = data / "fsaverage5"
    return sd.gm_mesh(d / "pial_left.gii.gz", d / "white_left.gii.gz")


def test_gm_mesh_from_paths_and_from_meshes_agree(gray_matter, data):
    gm, report = gray_matter
    assert gm.kind == "tetrahedral"
    assert report["input_vertices"] == 10242
    labels = gm.point_fields["source_surface"]
    assert set(np.unique(labels)) >= {1, 2}
    d = data / "fsaverage5"
    again, _ = sd.gm_mesh(sd.read(d / "pial_left.gii.gz"), sd.read(d / "white_left.gii.gz"))
    np.testing.assert_array_equal(again.vertices, gm.vertices)
    np.testing.assert_array_equal(again.tets, gm.tets)


def test_heat_field_meets_its_boundary_values(gray_matter):
    gm, _ = gray_matter
    h = sd.heat_field(gm)
    s = gm.point_fields["source_surface"]
    assert np.all(h["h"][s == 1] == 1) and np.all(h["h"][s == 2] == 0)
    assert h["h"].min() >= -1e-12 and h["h"].max() <= 1 + 1e-12
    assert h["tet_gradient"].shape == (gm.tets.shape[0], 3)
    np.testing.assert_array_equal(h["flux"], -h["tet_gradient"])


def test_thickness_follows_freesurfer(gray_matter, data):
    gm, _ = gray_matter
    t = sd.thickness(gm)
    fs = next(iter(sd.read(data / "fsaverage5" / "thick_left.gii.gz").values()))
    p = t["per_input"]
    assert p.shape == fs.shape == (10242,)
    cortex = (p > 0) & (fs > 0)
    assert cortex.sum() > 9000
    # FreeSurfer's own estimator differs; the two maps must still agree closely
    assert np.corrcoef(p[cortex], fs[cortex])[0, 1] > 0.85
    assert abs(p[cortex].mean() - fs[cortex].mean()) < 0.15 * fs[cortex].mean()
    assert t["failed"] < 0.01 * cortex.sum()
    closest = sd.thickness(gm, method="closest-point", cap=5.0)["per_input"]
    assert closest[cortex].max() <= 5.0
    with pytest.raises(sd.ParameterError, match="method"):
        sd.thickness(gm, method="laplace")


def test_thfs_rows_follow_the_pial_starts(gray_matter):
    gm, _ = gray_matter
    f, times, starts, vec = sd.thfs(gm, k=10, steps=5, vector=True)
    s = gm.point_fields["source_surface"]
    assert f.shape == (starts.shape[0], 5) and times.shape == (5,)
    assert np.all(s[starts] == 1) and np.all(np.diff(times) > 0)
    assert vec.shape == (10,)  # two PCA axes of the 5 times


def test_a_tet_mesh_without_labels_is_a_mesh_error(data):
    with pytest.warns(UserWarning, match="boundary faces"):
        ball = sd.read(data / "cgal_tet" / "sphere_demo.mesh")
    with pytest.raises(sd.MeshError, match="source_surface"):
        sd.thickness(ball)


def test_subject_pipeline_writes_and_resumes(tmp_path, data):
    d = data / "fsaverage5"
    out = tmp_path / "lh"
    s = sd.subject(d / "pial_left.gii.gz", d / "white_left.gii.gz", out, eigenpairs=10, landmarks=20)
    assert all(st["ran"] for st in s["stages"])
    assert json.loads((out / "summary.json").read_text())["stages"][0]["stage"] == s["stages"][0]["stage"]
    again = sd.subject(d / "pial_left.gii.gz", d / "white_left.gii.gz", out, eigenpairs=10, landmarks=20)
    assert not any(st["ran"] for st in again["stages"])
    with pytest.raises(sd.FileError, match="missing.gii"):
        sd.subject(tmp_path / "missing.gii", d / "white_left.gii.gz", tmp_path / "x")


def test_a_simulated_cohort_runs_and_its_effect_is_found(tmp_path, data):
    d = data / "fsaverage5"
    manifest = sd.simulate_cohort(d / "pial_left.gii.gz", d / "white_left.gii.gz", tmp_path / "sim", per_group=4)
    out = tmp_path / "out"
    s = sd.cohort_run(manifest, out, jobs=2, eigenpairs=10, landmarks=20)
    assert [r["status"] for r in s["rows"]] == ["done"] * 8
    assert sd.cohort_summary(manifest, out)["rows"] == s["rows"]
    r = sd.cohort_classify(out, ["AD", "CU"], features=["thickness"], landmarks=[0], folds=4, repeats=2)
    (row,) = r["rows"]
    assert row["n"] == 8 and row["positives"] == 4
    # the AD group is thinned by 30 % in a region: the linear SVM finds it
    assert row["acc"][0] >= 0.75
    with pytest.raises(sd.Error, match="XX"):
        sd.cohort_classify(out, ["AD", "XX"], features=["thickness"], landmarks=[0])
    # the same features as arrays, for any other learner
    t = sd.cohort_features(out, ["AD", "CU"], features=["thickness"], landmarks=[0, 10])
    assert t["ids"] == [r["id"] for r in s["rows"]]
    assert t["labels"] == ["AD"] * 4 + ["CU"] * 4
    # every cortex vertex (the medial wall is NaN and left out), the columns named
    cols = np.array(t["vertices"]["thickness_L0"])
    assert 9000 < t["tables"]["thickness_L0"].shape[1] == cols.size < 10242
    assert t["tables"]["thickness_L10"].shape == (8, 10)
    assert "paired by index" in t["pairing"]
    # thinner in the AD group where the simulation thinned it
    full = t["tables"]["thickness_L0"]
    region = np.load(tmp_path / "sim" / "region.npy")
    w = region[cols] > 0.5
    assert full[:4, w].mean() < 0.9 * full[4:, w].mean()
    check_stats_against_numpy_and_mne(out, full, cols, manifest)


def check_stats_against_numpy_and_mne(out, y, cols, manifest):
    """cohort_stats against an ordinary least squares fit by numpy and scipy, and its TFCE
    against MNE-Python's on the same surface graph, H, E and step."""
    import scipy.sparse
    import scipy.stats
    from mne.stats.cluster_level import _find_clusters

    r = sd.cohort_stats(out, ["AD", "CU"], covariates=["effect"], permutations=50, tfce_extent="count")
    rows = [line.split("\t") for line in open(manifest).read().splitlines()]
    header, rows = rows[0], rows[1:]
    effect = np.array([float(row[header.index("effect")]) for row in rows])
    group = np.array([row[header.index("label")] == "AD" for row in rows], float)
    x = np.column_stack([np.ones(len(rows)), effect, group])
    assert r["columns"] == ["intercept", "effect", "group"]
    beta, rss, rank, _ = np.linalg.lstsq(x, y, rcond=None)
    df = len(rows) - rank
    sigma2 = rss / df
    c = np.array([0.0, 0.0, 1.0])
    var = c @ np.linalg.inv(x.T @ x) @ c
    t = beta[2] / np.sqrt(sigma2 * var)
    p = 2 * scipy.stats.t.sf(np.abs(t), df)
    assert r["df"] == df
    np.testing.assert_allclose(r["t"][cols], t, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(r["p"][cols], p, rtol=1e-10, atol=1e-300)
    # TFCE: the analysis's graph is the first subject's pial triangles on the vertices kept.
    pial_path = rows[0][header.index("pial")]
    pial = sd.read(os.path.join(os.path.dirname(manifest), pial_path))
    faces = pial.faces
    n = len(pial.vertices)
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    adj = scipy.sparse.coo_array((np.ones(len(edges)), (edges[:, 0], edges[:, 1])), shape=(n, n))
    adj = ((adj + adj.T) > 0).astype(float).tocsr()[cols][:, cols].tocoo()
    tt = r["t"][cols]
    dh = r["tfce_dh"]
    for sign in (1, -1):
        _, mne_scores = _find_clusters(
            sign * tt, dict(start=dh, step=dh, h_power=2.0, e_power=1.0), tail=1, adjacency=adj
        )
        ours = sign * r["tfce"][cols]
        on = sign * tt > 0
        np.testing.assert_allclose(ours[on], mne_scores[on], rtol=1e-9, atol=1e-9)


def test_a_native_cohort_from_its_subjects_dir_is_compared_on_the_template(tmp_path, data):
    d = data / "fsaverage5"
    labels = sd.simulate_cohort(
        d / "pial_left.gii.gz", d / "white_left.gii.gz", tmp_path / "sim", per_group=4,
        effect=0.4, sphere=d / "sphere_left.gii.gz",
    )
    manifest = tmp_path / "cohort.tsv"
    left_out = sd.cohort_manifest(tmp_path / "sim" / "subjects", manifest, labels=labels)
    assert left_out == []
    out = tmp_path / "out"
    s = sd.cohort_run(manifest, out, jobs=2, eigenpairs=10, landmarks=20, faces=8000, max_volume=20.0)
    assert [r["status"] for r in s["rows"]] == ["done"] * 8
    # every subject has a mesh of its own: vertex i of two subjects is no common place
    with pytest.raises(sd.Error, match="template"):
        sd.cohort_classify(out, ["AD", "CU"], features=["thickness"], landmarks=[0])
    template = tmp_path / "sim" / "template"
    t = sd.cohort_features(out, ["AD", "CU"], features=["thickness"], landmarks=[0], template=template)
    assert "template" in t["pairing"]
    cols = np.array(t["vertices"]["thickness_L0"])
    full = t["tables"]["thickness_L0"]
    region = np.load(tmp_path / "sim" / "region.npy")
    w = region[cols] > 0.5
    assert full[:4, w].mean() < 0.9 * full[4:, w].mean()
    r = sd.cohort_classify(
        out, ["AD", "CU"], features=["thickness"], landmarks=[0], folds=4, repeats=2,
        template=template, fwhm=5.0, covariates=["age"],
    )
    assert r["rows"][0]["acc"][0] >= 0.75
    assert r["settings"]["covariates"] == ["age"]


def test_a_spike_the_moves_may_not_touch_is_remeshed_and_reported(data):
    d = data / "fsaverage5"
    pial, white = sd.read(d / "pial_left.gii.gz"), sd.read(d / "white_left.gii.gz")
    # Pial vertex 5000 moved past a neighbour along their edge: its fan folds over.
    u = 5000
    v = next(int(w) for f in pial.faces if u in f for w in f if w != u)
    x = pial.vertices.copy()
    x[u] = x[v] + 0.6 * (x[v] - x[u])
    spiked = sd.Mesh(x, pial.faces)
    with pytest.raises(sd.MeshingError, match="remesh"):
        sd.gm_mesh(spiked, white, rounds=0, escalate=0, remesh=0)
    gm, report = sd.gm_mesh(spiked, white, rounds=0, escalate=0)
    removed = [c["removed"] for c in report["remeshed"]]
    assert 1 <= len(removed) <= 2 and set(removed) <= {u, v}
    assert [r["step"] for r in report["rounds"]][0] == "remesh"
    assert not np.isin(removed, gm.point_fields["source_vertex"]).any()
    assert any("local remeshing" in w for w in report["warnings"])
