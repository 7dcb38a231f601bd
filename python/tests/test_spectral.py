"""Operators and spectra against LaPy, closed forms and identities; descriptors; geodesics."""

import threading
import time

import lapy
import numpy as np
import pytest
import scipy.sparse

import spdeshape as sd
from conftest import icosphere


def rel(a, b):
    return np.abs(a - b) / np.maximum(np.abs(b), 1e-300)


def test_eigenvalues_equal_lapy_on_a_surface(cow):
    evals, evecs = sd.eigenpairs(cow, 20)
    le, lv = lapy.Solver(sd.to_lapy(cow)).eigs(k=20)
    assert abs(evals[0]) < 1e-10 and abs(le[0]) < 1e-10
    assert rel(evals[1:], le[1:]).max() < 1e-8
    # the eigenvectors span the same lines: |<φ_i, M ψ_i>| = 1
    _, m = sd.operators(cow)
    d = np.abs(np.einsum("ij,ij->j", evecs, m @ lv))
    assert np.abs(d[1:] - 1).max() < 1e-6
    # the inertia certificate: 20 eigenvalues below the shift, all of them computed
    _, _, info = sd.eigenpairs(cow, 20, return_info=True)
    (c,) = info["certificates"]
    assert c["holds"] and c["count"] == c["computed"] == 20
    assert evals[19] < c["shift"] < le[19] * (1 + 1e-5)


def test_eigenvalues_equal_lapy_on_a_tet_mesh(data):
    with pytest.warns(UserWarning, match="boundary faces"):
        ball = sd.read(data / "cgal_tet" / "sphere_tetremesh.mesh")
    assert ball.kind == "tetrahedral"
    evals, _ = sd.eigenpairs(ball, 12)
    le, _ = lapy.Solver(sd.to_lapy(ball)).eigs(k=12)
    assert rel(evals[1:], le[1:]).max() < 1e-8


def test_operators_equal_lapy_and_keep_the_identities(cow):
    k, m = sd.operators(cow)
    assert isinstance(k, scipy.sparse.csc_matrix) and k.shape == (cow.n_vertices,) * 2
    s = lapy.Solver(sd.to_lapy(cow))
    assert abs(k - s.stiffness).max() <= 1e-12 * abs(k).max()
    assert abs(m - s.mass).max() <= 1e-12 * abs(m).max()
    one = np.ones(cow.n_vertices)
    assert np.abs(k @ one).max() < 1e-10 * abs(k).max()
    assert abs(k - k.T).max() == 0 and abs(m - m.T).max() == 0
    # the total consistent mass is the area; the lumped mass is diagonal with the same total
    v, f = cow.vertices, cow.faces
    area = 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1).sum()
    assert abs(m.sum() - area) < 1e-12 * area
    _, ml = sd.operators(cow, mass="lumped")
    assert abs(ml - scipy.sparse.diags(ml.diagonal())).max() == 0
    assert abs(ml.sum() - area) < 1e-12 * area


def test_sphere_spectrum_and_scaling_law():
    # Laplace-Beltrami on the unit sphere: l(l+1) with multiplicity 2l+1
    m = icosphere(4)
    evals, _ = sd.eigenpairs(m, 16)
    exact = np.repeat([0, 2, 6, 12], [1, 3, 5, 7])
    assert rel(evals[1:], exact[1:]).max() < 1e-2
    for lo, hi in ((1, 4), (4, 9), (9, 16)):  # the multiplets stay together
        assert np.ptp(evals[lo:hi]) < 1e-2 * evals[lo]
    # scaling the shape by b divides the eigenvalues by b^2 (to solver precision)
    b = 3.0
    e3, _ = sd.eigenpairs(sd.Mesh(b * m.vertices, faces=m.faces), 16)
    assert rel(e3[1:] * b**2, evals[1:]).max() < 1e-8


def test_hks_is_its_formula_and_siwks_is_scale_invariant(cow):
    evals, evecs = sd.eigenpairs(cow, 30)
    values, times = sd.hks(evals, evecs, times=10)
    assert values.shape == (cow.n_vertices, 10) and times.shape == (10,)
    lam, phi = evals[1:], evecs[:, 1:]
    direct = (phi**2) @ np.exp(-np.outer(lam, times))
    np.testing.assert_allclose(values, direct, rtol=1e-12, atol=1e-14)
    assert np.isclose(times[0], 4 * np.log(10) / lam[-1]) and np.isclose(times[-1], 4 * np.log(10) / lam[0])
    w, _ = sd.siwks(evals, evecs, dim=2)
    big = sd.Mesh(7.0 * cow.vertices, faces=cow.faces)
    e2, v2 = sd.eigenpairs(big, 30)
    w2, _ = sd.siwks(e2, v2, dim=2)
    assert np.abs(w2 - w).max() < 1e-6 * np.abs(w).max()
    wk, _ = sd.wks(evals, evecs, energies=20)
    assert wk.shape == (cow.n_vertices, 20) and (wk >= 0).all()
    si, freq = sd.sihks(evals, evecs)
    assert si.shape == (cow.n_vertices, 6) and list(freq) == list(range(6))


def test_siwks_distance_map_is_a_symmetric_graph(cow):
    evals, evecs = sd.eigenpairs(cow, 20)
    w, _ = sd.siwks(evals, evecs, dim=2, energies=30)
    s = sd.siwks_distance(cow, w, knn=8)
    assert s.shape == (cow.n_vertices,) * 2
    assert abs(s - s.T).max() == 0 and s.diagonal().max() == 0
    assert (s.data >= 0).all() and (s.data <= 30).all()
    assert (s.getnnz(axis=1) >= 8).all()


def test_geodesic_against_the_great_circle_distance():
    errors = []
    for level in (4, 5):
        m = icosphere(level)
        x = m.vertices
        d = sd.geodesic(m, 0)
        exact = np.arccos(np.clip(x @ x[0], -1, 1))
        errors.append(np.abs(d - exact).max())
        assert d[0] == pytest.approx(0, abs=1e-12)
    # about 1% of the half circumference at 10,242 vertices, and shrinking with refinement
    assert errors[1] < 0.01 * np.pi
    assert errors[1] < 0.8 * errors[0]


def test_curvatures_of_the_unit_sphere():
    c = sd.curvatures(icosphere(4))
    assert np.abs(c["mean"] - 1).max() < 1e-4
    assert np.abs(c["gaussian"] - 1).max() < 3e-3


def test_bad_arguments_raise_parameter_errors(cow):
    with pytest.raises(sd.ParameterError, match="mass"):
        sd.operators(cow, mass="diagonal")
    with pytest.raises(sd.ParameterError):
        sd.eigenpairs(cow, cow.n_vertices + 1)
    with pytest.raises(sd.ParameterError, match="source"):
        sd.geodesic(cow, cow.n_vertices)
    evals, evecs = sd.eigenpairs(cow, 5)
    with pytest.raises(sd.ParameterError, match="columns"):
        sd.hks(evals[:4], evecs)
    with pytest.raises(sd.ParameterError):
        sd.eigenpairs(sd.Mesh(cow.vertices), 5)  # a point cloud has no operators


def test_the_gil_is_released_during_long_work():
    m = icosphere(5)
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    start = time.perf_counter()
    sd.eigenpairs(m, 40)
    end = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    # a held GIL would leave the counter one tick per switch interval at most
    assert len(during) > 0.2 * (end - start) / 0.001 * 0.1
    assert max(np.diff([start] + during + [end])) < 0.5 * (end - start)


def test_bad_descriptor_settings_are_errors_not_crashes(cow):
    evals, evecs = sd.eigenpairs(cow, 6)
    with pytest.raises(sd.ParameterError, match="dtau"):
        sd.sihks(evals, evecs, dtau=1e-9)  # would need 6e9 time samples
    with pytest.raises(sd.ParameterError, match="time"):
        sd.hks(evals, evecs, times=0)
    with pytest.raises(sd.ParameterError, match="energies"):
        sd.wks(evals, evecs, energies=1)
    with pytest.raises(sd.ParameterError, match="finite"):
        sd.hks(evals * np.nan, evecs)
    with pytest.raises(sd.ParameterError, match="dimension"):
        sd.siwks(evals, evecs, dim=4)
    strings = sd.Mesh(cow.vertices, faces=cow.faces, point_fields={"s": np.array(["x"] * cow.n_vertices)})
    with pytest.raises(sd.ParameterError, match="numbers"):
        sd.operators(strings)


def test_a_memory_limit_refuses_an_absurd_request_at_once():
    m = icosphere(4)  # 2,562 vertices
    sd.set_max_memory("1M")
    try:
        # 2,000 eigenvectors alone are 41 MB: refused before any factorization.
        with pytest.raises(sd.ParameterError, match="eigenvectors of 2562 vertices needs about"):
            sd.eigenpairs(m, 2000)
        with pytest.raises(sd.ParameterError, match="cannot read the size"):
            sd.set_max_memory("lots")
    finally:
        sd.set_max_memory(None)
    values, _ = sd.eigenpairs(m, 3)
    assert len(values) == 3  # k pairs, the null one included


def test_ac_curves_are_bounded_by_the_curvature_ordering(cow):
    # The reference takes the vertices by decreasing score, so its partial sums bound every
    # other selection's from above, landmark by landmark.
    c = sd.ac_curves(cow, methods=["ppd", "saliency"], n=40)
    assert list(c) == ["max (by curvature)", "ppd", "saliency"]
    top = c["max (by curvature)"]
    assert all(len(v) == 40 for v in c.values())
    for name in ("ppd", "saliency"):
        assert np.all(c[name] <= top + 1e-12), name
        assert np.all(np.diff(c[name]) >= 0)
    with pytest.raises(sd.ParameterError):
        sd.ac_curves(cow, methods=["no-such-method"])
