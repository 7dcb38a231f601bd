"""Pictures from Python: the renderer's array and PNG, the viewer page."""

import numpy as np
import pytest

import spdeshape as sd
from conftest import icosphere


def test_render_returns_the_picture_and_writes_the_same_png(tmp_path):
    m = icosphere(4)
    m.point_fields["z"] = m.vertices[:, 2].copy()
    img = sd.render(m, "z", units="mm", view="top", size=(400, 300), output=tmp_path / "a.png")
    assert img.shape == (300, 400, 3) and img.dtype == np.uint8
    assert (tmp_path / "a.png").read_bytes()[1:4] == b"PNG"
    again = sd.render(m, "z", units="mm", view="top", size=(400, 300))
    np.testing.assert_array_equal(img, again)
    # seen from above, the pole (z = 1) is at the middle of the sphere's disc: the map's top
    covered = (img < 250).any(axis=2)
    rows, cols = np.nonzero(covered[: int(300 * 0.86)])
    cy, cx = int(rows.mean()), int(cols.mean())
    np.testing.assert_allclose(img[cy, cx], [0xFD, 0xE7, 0x25], atol=3)
    with pytest.raises(sd.ParameterError, match="values for"):
        sd.render(m, np.zeros(3))
    with pytest.raises(sd.ParameterError, match="no point field"):
        sd.render(m, "nope")
    with pytest.raises(sd.ParameterError, match="landmark"):
        sd.render(m, landmarks=[m.n_vertices])


def test_a_tet_cut_and_the_viewer_page(tmp_path, data):
    with pytest.warns(UserWarning):
        ball = sd.read(data / "cgal_tet" / "sphere_tetremesh.mesh")
    r = np.linalg.norm(ball.vertices - ball.vertices.mean(axis=0), axis=1)
    c = ball.vertices.mean(axis=0)
    img = sd.render(ball, r, cut=(c, (0, 0, 1)), section_only=True, size=(300, 300))
    assert (img < 250).any(axis=2).mean() > 0.2
    sd.view(ball, tmp_path / "v.html", landmarks=[0, 1])
    page = (tmp_path / "v.html").read_text()
    assert "spdeshape-data" in page and "three 0." in page
    assert not (tmp_path / "w.html").exists()
    with pytest.raises(sd.ParameterError):
        sd.view(ball, tmp_path / "w.html", landmarks=[10**9])
    assert not (tmp_path / "w.html").exists()
