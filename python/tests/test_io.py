"""Reading and writing, round trips through nibabel and trimesh, and bad input."""

import csv

import nibabel as nib
import numpy as np
import pytest
import trimesh

import spdeshape as sd


def test_gifti_read_equals_nibabel(data):
    path = data / "fsaverage5" / "pial_left.gii.gz"
    m = sd.read(path)
    coords, faces = nib.load(path).agg_data(("pointset", "triangle"))
    assert m.kind == "triangle"
    np.testing.assert_array_equal(m.vertices, coords.astype(np.float64))
    np.testing.assert_array_equal(m.faces, faces)


def test_gifti_round_trip_through_nibabel(tmp_path, data):
    m = sd.read(data / "fsaverage5" / "white_left.gii.gz")
    m.point_fields["z"] = m.vertices[:, 2].copy()
    # ours -> nibabel
    sd.write(tmp_path / "a.gii", m)
    coords, faces = nib.load(tmp_path / "a.gii").agg_data(("pointset", "triangle"))
    np.testing.assert_array_equal(coords, m.vertices.astype(coords.dtype))
    np.testing.assert_array_equal(faces, m.faces)
    # nibabel -> ours, in memory and through a file
    img = sd.to_gifti(m)
    back = sd.from_gifti(img)
    np.testing.assert_array_equal(back.vertices, m.vertices)
    np.testing.assert_array_equal(back.faces, m.faces)
    nib.save(img, tmp_path / "b.gii")
    again = sd.read(tmp_path / "b.gii")
    np.testing.assert_array_equal(again.vertices, m.vertices)
    np.testing.assert_array_equal(again.faces, m.faces)


def test_trimesh_round_trip(tmp_path, data):
    m = sd.read(data / "cgal" / "cow.off")
    tm = sd.to_trimesh(m)
    assert tm.vertices.shape == m.vertices.shape
    back = sd.from_trimesh(tm)
    np.testing.assert_array_equal(back.vertices, m.vertices)
    np.testing.assert_array_equal(back.faces, m.faces)
    # our PLY read by trimesh (no merging), and trimesh's export read by us
    sd.write(tmp_path / "cow.ply", m)
    t2 = trimesh.load(tmp_path / "cow.ply", process=False)
    np.testing.assert_array_equal(np.asarray(t2.vertices), m.vertices)
    np.testing.assert_array_equal(np.asarray(t2.faces), m.faces)
    tm.export(tmp_path / "t.off")
    m3 = sd.read(tmp_path / "t.off")
    np.testing.assert_allclose(m3.vertices, m.vertices, rtol=0, atol=1e-7)
    np.testing.assert_array_equal(m3.faces, m.faces)


def test_fields_survive_a_vtu_round_trip(tmp_path, cow):
    m = cow.copy()
    m.point_fields["x"] = m.vertices[:, 0] * 2.5
    m.point_fields["id"] = np.arange(m.n_vertices)
    m.point_fields["normal"] = np.tile([0.0, 0.0, 1.0], (m.n_vertices, 1))
    m.cell_fields["face_id"] = np.arange(m.faces.shape[0], dtype=float)
    sd.write(tmp_path / "cow.vtu", m)
    r = sd.read(tmp_path / "cow.vtu")
    np.testing.assert_array_equal(r.vertices, m.vertices)
    np.testing.assert_array_equal(r.faces, m.faces)
    np.testing.assert_array_equal(r.point_fields["x"], m.point_fields["x"])
    assert np.issubdtype(r.point_fields["id"].dtype, np.integer)
    np.testing.assert_array_equal(r.point_fields["id"], np.arange(m.n_vertices))
    assert r.point_fields["normal"].shape == (m.n_vertices, 3)
    np.testing.assert_array_equal(r.cell_fields["face_id"], m.cell_fields["face_id"])


def test_fields_only_files(tmp_path, data):
    fs = sd.read(data / "fsaverage5" / "thick_left.gii.gz")
    assert isinstance(fs, dict)
    (values,) = fs.values()
    assert values.shape == (10242,)
    sd.write_fields(tmp_path / "t.npy", {"thickness": values})
    np.testing.assert_array_equal(np.load(tmp_path / "t.npy"), values)


def malformed_cases(data_dir):
    with open(data_dir / "malformed" / "EXPECTED.tsv") as f:
        rows = [r for r in csv.reader(f, delimiter="\t") if r and not r[0].startswith("#")]
    return [(r[0], r[2]) for r in rows[1:]]


def test_every_malformed_file_raises_file_error(data):
    names = malformed_cases(data)
    assert len(names) > 10
    for name, message in names:
        path = data / "malformed" / name
        with pytest.raises((sd.FileError, sd.MeshError)) as e:
            sd.read(path)
        assert isinstance(e.value, ValueError)
        assert name in str(e.value), str(e.value)
        assert message in str(e.value), str(e.value)


def test_missing_file_and_unknown_format(tmp_path):
    with pytest.raises(sd.FileError, match="nothing-here.off"):
        sd.read(tmp_path / "nothing-here.off")
    (tmp_path / "a.xyzzy").write_text("1 2 3\n")
    with pytest.raises(sd.FileError):
        sd.read(tmp_path / "a.xyzzy")


def test_failed_write_leaves_no_file(tmp_path, cow):
    with pytest.raises(sd.FileError):
        sd.write(tmp_path / "cow.unknownformat", cow)
    assert list(tmp_path.iterdir()) == []
    tets = sd.Mesh(np.eye(4, 3), tets=[[0, 1, 2, 3]])
    with pytest.raises(sd.Error):
        sd.write(tmp_path / "tet.off", tets)  # OFF holds no tets
    assert list(tmp_path.iterdir()) == []


def test_mesh_checks_its_invariants():
    v = np.zeros((3, 3))
    with pytest.raises(sd.MeshError, match="row 1"):
        sd.Mesh(v, faces=[[0, 1, 2], [0, 1, 3]])
    with pytest.raises(sd.MeshError, match="vertex 2"):
        sd.Mesh([[0, 0, 0], [1, 0, 0], [np.nan, 0, 0]], faces=[[0, 1, 2]])
    with pytest.raises(sd.ParameterError):
        sd.Mesh(np.zeros((3, 2)))
    with pytest.raises(sd.ParameterError, match="needs 3 rows"):
        sd.Mesh(v, faces=[[0, 1, 2]], point_fields={"f": np.zeros(4)})
    # repeated indices are caught by the Rust check, with the element named
    bad = sd.Mesh(np.eye(3), faces=[[0, 0, 1]])
    with pytest.raises(sd.MeshError, match="0"):
        sd.operators(bad)


def test_what_reading_changed_is_a_warning(data):
    with pytest.warns(UserWarning, match="P.off: 23 polygons .* split"):
        m = sd.read(data / "cgal" / "P.off")
    assert m.kind == "triangle"


def test_write_with_extra_fields_and_lapy_round_trip(tmp_path, cow, data):
    sd.write(tmp_path / "cow.vtu", cow, fields={"z": cow.vertices[:, 2]})
    assert "z" not in cow.point_fields
    np.testing.assert_array_equal(sd.read(tmp_path / "cow.vtu").point_fields["z"], cow.vertices[:, 2])
    with pytest.warns(UserWarning, match="boundary faces"):
        ball = sd.read(data / "cgal_tet" / "sphere_tetremesh.mesh")
    for m in (cow, ball):
        back = sd.from_lapy(sd.to_lapy(m))
        assert back.kind == m.kind
        np.testing.assert_array_equal(back.vertices, m.vertices)
        np.testing.assert_array_equal(back.cells, m.cells)


def test_repair_welds_a_trimesh_soup_and_maps_values_back():
    # trimesh's own icosphere, unwelded (every face its own corners): trimesh's merge is
    # the independent reference for which corners belong together.
    tm = trimesh.creation.icosphere(subdivisions=2)
    soup = tm.vertices[tm.faces.reshape(-1)]
    faces = np.arange(len(soup)).reshape(-1, 3)
    m = sd.Mesh(soup, faces=faces, point_fields={"x": soup[:, 0].copy()})
    fixed, report = sd.repair(m)
    assert fixed.n_vertices == len(tm.vertices)
    assert len(fixed.faces) == len(tm.faces)
    vm = report["vertex_map"]
    assert vm.dtype == np.int64 and vm.shape == (len(soup),) and vm.min() >= 0
    # Per-vertex results on the repaired mesh map back to the input's corners.
    np.testing.assert_allclose(fixed.vertices[vm], soup, atol=1e-12)
    np.testing.assert_array_equal(fixed.point_fields["x"][vm], soup[:, 0])
    assert len(report["welded"]) == len(soup) - len(tm.vertices)
    # A closed surface faces outward: its signed volume is trimesh's.
    out = trimesh.Trimesh(fixed.vertices, fixed.faces, process=False)
    assert out.is_winding_consistent and out.volume == pytest.approx(tm.volume, rel=1e-12)


def test_repair_refuses_a_point_cloud_and_a_bad_tolerance():
    pts = sd.Mesh(np.random.default_rng(0).normal(size=(10, 3)))
    with pytest.raises(sd.MeshError, match="point clouds"):
        sd.repair(pts)
    tm = trimesh.creation.box()
    box = sd.Mesh(tm.vertices, faces=tm.faces)
    with pytest.raises(sd.MeshError, match="weld tolerance"):
        sd.repair(box, weld_tolerance=-1.0)


def test_info_describes_a_file_as_the_command_line_does(tmp_path):
    # A surface with a hole and an unused vertex: described, not refused.
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [5, 5, 5]], dtype=float)
    f = np.array([[0, 1, 2], [1, 3, 2]])
    p = tmp_path / "m.off"
    p.write_text("OFF\n5 2 0\n" + "".join(f"{a} {b} {c}\n" for a, b, c in v) + "".join(f"3 {a} {b} {c}\n" for a, b, c in f))
    r = sd.info(p)
    assert (r["kind"], r["format"], r["vertices"], r["triangles"]) == ("triangle mesh", "off", 5, 2)
    assert r["area"] == pytest.approx(1.0)
    t = r["topology"]
    assert (t["components"], t["unreferenced_vertices"], t["closed"]) == (1, 1, False)
    assert t["boundary_loops"] == [4]
    assert r["bounding_box"] == [[0, 0, 0], [5, 5, 5]]
