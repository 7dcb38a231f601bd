"""TetGen against Gmsh's HXT (and Gmsh's own Delaunay) on the shells gm-mesh tetrahedralizes.

For each case, `spdeshape gm-mesh` runs with TetGen (its default) and keeps TetGen's folder
(SPDESHAPE_TETGEN_KEEP): the shell it meshed (gm.poly) and TetGen's output. The same shell is
written as a Gmsh mesh (MSH 2.2, one discrete surface per marker: pial, white, medial band)
and meshed by the gmsh program (a separate process, GPL, never linked) with

  * HXT (`Mesh.Algorithm3D = 10`, Marot, Pellerin and Remacle 2019) on 2 threads, with and
    without Gmsh's optimization pass (`Mesh.Optimize`);
  * Gmsh's Delaunay (`Mesh.Algorithm3D = 1`), one thread.

The nearest equivalents of TetGen's bounds: HXT has no radius-edge bound (its refinement
follows a size field interpolated from the surface's edge lengths), and the volume bound
0.8 becomes `Mesh.MeshSizeMax`, the edge of the regular tet of that volume ((6 sqrt(2) V)^(1/3)).

Printed per case and mesher: wall time, exit status, whether the surface triangles came back
unchanged (Steiner points on the boundary change them), vertices, tets, the smallest
dihedral angle and the smallest and mean mean-ratio quality (12 (3V)^(2/3) / sum of the
squared edges: 1 for the regular tet). Where a Gmsh mesh keeps the surface, its 50 smallest
non-null Laplace-Beltrami eigenvalues (`spdeshape spectrum`) are compared with TetGen's, and
so is cortical thickness (`spdeshape thickness`, streamlines): the Gmsh mesh gets the labels
of TetGen's mesh (`source_surface`, `source_vertex`) at the same surface points, and the
mean over the pial and white vertices and the change at each of them are printed.

Usage (scripts/bench-mesher-peers.sh installs gmsh from PyPI first):
  target/gmsh/bin/python scripts/bench-mesher-peers.py [--case NAME ...]
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import meshio
import numpy as np

CASES = {
    "fsaverage5-lh": ("tests/data/fsaverage5/pial_left.gii.gz", "tests/data/fsaverage5/white_left.gii.gz", None),
    "S1-lh-120k": ("bench-data/pycortex_S1/pia_lh.gii", "bench-data/pycortex_S1/wm_lh.gii", 120000),
    "S1-lh-full": ("bench-data/pycortex_S1/pia_lh.gii", "bench-data/pycortex_S1/wm_lh.gii", None),
}


def read_poly(path):
    lines = [l for l in open(path).read().split("\n") if l and not l.startswith("#")]
    n = int(lines[0].split()[0])
    pts = np.array([[float(x) for x in l.split()[1:4]] for l in lines[1 : 1 + n]])
    nf = int(lines[1 + n].split()[0])
    faces, marks = [], []
    i = 2 + n
    for _ in range(nf):
        marks.append(int(lines[i].split()[2]))
        faces.append([int(x) for x in lines[i + 1].split()[1:4]])
        i += 2
    return pts, np.array(faces), np.array(marks)


def write_msh(path, pts, faces, marks):
    with open(path, "w") as o:
        o.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % len(pts))
        for k, p in enumerate(pts):
            o.write("%d %.17g %.17g %.17g\n" % (k + 1, *p))
        o.write("$EndNodes\n$Elements\n%d\n" % len(faces))
        for k, (f, m) in enumerate(zip(faces, marks)):
            o.write("%d 2 2 %d %d %d %d %d\n" % (k + 1, m, m, f[0] + 1, f[1] + 1, f[2] + 1))
        o.write("$EndElements\n")


def read_msh(path):
    """Nodes (by tag order) and tets of an MSH 2.2 ASCII file."""
    txt = open(path).read().split("\n")
    i = txt.index("$Nodes") + 1
    n = int(txt[i])
    rows = np.array([[float(x) for x in l.split()] for l in txt[i + 1 : i + 1 + n]])
    order = np.argsort(rows[:, 0])
    tags = rows[order, 0].astype(np.int64)
    pts = rows[order, 1:4]
    index = {t: k for k, t in enumerate(tags)}
    i = txt.index("$Elements") + 1
    m = int(txt[i])
    tets = []
    for l in txt[i + 1 : i + 1 + m]:
        v = l.split()
        if v[1] == "4":
            nt = int(v[2])
            tets.append([index[int(x)] for x in v[3 + nt : 7 + nt]])
    return tags, pts, np.array(tets)


def read_tetgen(folder):
    node = [l.split() for l in open(os.path.join(folder, "gm.1.node")) if l.strip() and not l.startswith("#")]
    pts = np.array([[float(x) for x in r[1:4]] for r in node[1:]])
    ele = [l.split() for l in open(os.path.join(folder, "gm.1.ele")) if l.strip() and not l.startswith("#")]
    tets = np.array([[int(x) for x in r[1:5]] for r in ele[1:]])
    return pts, tets


def boundary_faces(tets):
    """The faces of the tets seen once, each sorted, in sorted order."""
    f = np.concatenate([tets[:, [1, 2, 3]], tets[:, [0, 2, 3]], tets[:, [0, 1, 3]], tets[:, [0, 1, 2]]])
    f = np.sort(f, axis=1)
    u, c = np.unique(f, axis=0, return_counts=True)
    return u[c == 1]


def quality(pts, tets):
    p = pts[tets]
    e = [p[:, j] - p[:, i] for i, j in [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]]
    vol = np.abs(np.einsum("ij,ij->i", e[0], np.cross(e[1], e[2]))) / 6.0
    l2 = sum((x * x).sum(1) for x in e)
    mr = 12.0 * (3.0 * vol) ** (2.0 / 3.0) / l2
    # Dihedral angles: between the normals of the two faces at each edge.
    faces = [(1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1)]
    nrm = []
    for a, b, c in faces:
        n = np.cross(p[:, b] - p[:, a], p[:, c] - p[:, a])
        nrm.append(n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300))
    dmin = np.full(len(tets), np.pi)
    for i in range(4):
        for j in range(i + 1, 4):
            cos = -(nrm[i] * nrm[j]).sum(1)
            dmin = np.minimum(dmin, np.arccos(np.clip(cos, -1, 1)))
    return {
        "min dihedral (deg)": float(np.degrees(dmin.min())),
        "min mean ratio": float(mr.min()),
        "mean mean ratio": float(mr.mean()),
    }


def spectrum(exe, mesh, out):
    subprocess.run([exe, "spectrum", "-k", "50", "-q", "-o", out, mesh], check=True)
    lam = np.loadtxt(out + ".tsv", skiprows=1, usecols=1)
    return lam[1:]


def thickness(exe, mesh, out):
    """Thickness at each surface vertex of `mesh`, keyed by its coordinates, and the mean."""
    subprocess.run([exe, "thickness", "-q", "-o", out, mesh], check=True)
    m = meshio.read(out)
    side = m.point_data["source_surface"]
    on = (side == 1) | (side == 2)
    th = m.point_data["thickness"]
    keyed = {tuple(p): t for p, t in zip(m.points[on], th[on])}
    return keyed, float(np.nanmean(th[on]))


def change(a, b):
    """Largest, 99th percentile and median |b - a| at the vertices both have (by coordinates)."""
    d = np.array([abs(b[k] - t) for k, t in a.items() if k in b])
    return "%.2e / %.2e / %.2e (%d vertices)" % (np.nanmax(d), np.nanpercentile(d, 99), np.nanmedian(d), len(d))


def labelled_copy(gm_vtu, gp, gt, out):
    """Writes the Gmsh mesh (points gp, tets gt) with TetGen's mesh's source labels, matched
    by exact coordinates (both keep the surface's points)."""
    m = meshio.read(gm_vtu)
    lab = {tuple(p): (s, v) for p, s, v in zip(m.points, m.point_data["source_surface"],
                                                 m.point_data["source_vertex"]) if s in (1, 2)}
    side = np.zeros(len(gp))
    src = np.full(len(gp), -1.0)
    for i, p in enumerate(gp):
        if tuple(p) in lab:
            side[i], src[i] = lab[tuple(p)]
    meshio.write(out, meshio.Mesh(gp, [("tetra", gt)], point_data={"source_surface": side,
                                                                   "source_vertex": src}))


def gmsh_run(gmsh, folder, alg, optimize, threads, size_max, limit):
    geo = os.path.join(folder, "mesh_%d_%d.geo" % (alg, optimize))
    out = os.path.join(folder, "out_%d_%d.msh" % (alg, optimize))
    with open(geo, "w") as g:
        g.write('Merge "shell.msh";\nSurface Loop(1) = {1, 2, 3};\nVolume(1) = {1};\n')
        g.write("Physical Volume(1) = {1};\n")
        g.write("Mesh.Algorithm3D = %d;\nMesh.Optimize = %d;\n" % (alg, optimize))
        g.write("Mesh.MeshSizeMax = %.6g;\nMesh.MshFileVersion = 2.2;\n" % size_max)
        g.write('Mesh 3;\nSave "%s";\n' % os.path.basename(out))
    t = time.perf_counter()
    try:
        r = subprocess.run([gmsh, "-nt", str(threads), os.path.basename(geo), "-0"], cwd=folder,
                           capture_output=True, text=True, timeout=limit)
        code, log = r.returncode, r.stdout + r.stderr
    except subprocess.TimeoutExpired:
        code, log = "timeout", ""
    s = time.perf_counter() - t
    steiner = len(re.findall(r"Steiner point inserted|Added \d+ Steiner", log))
    ok = code == 0 and os.path.exists(out)
    return s, code, steiner, (out if ok else None), log


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", action="append", choices=sorted(CASES), help="default: all")
    ap.add_argument("--spdeshape", default="target/release/spdeshape")
    ap.add_argument("--gmsh", default=shutil.which("gmsh") or "gmsh")
    ap.add_argument("--max-volume", type=float, default=0.8)
    ap.add_argument("--time-limit", type=float, default=600)
    a = ap.parse_args()
    ver = subprocess.run([a.gmsh, "--version"], capture_output=True, text=True)
    print("gmsh %s (%s); TetGen from gm-mesh's report" % ((ver.stdout + ver.stderr).strip(), a.gmsh))
    size_max = (6 * np.sqrt(2) * a.max_volume) ** (1 / 3)
    print("Mesh.MeshSizeMax = %.4f (regular tet of volume %g)" % (size_max, a.max_volume))
    cols = ["case", "mesher", "seconds", "status", "boundary", "vertices", "tets", "min dihedral (deg)",
            "min mean ratio", "mean mean ratio", "lambda change (largest / median)",
            "mean thickness (mm)", "thickness change, mm (largest / 99th percentile / median)"]
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))

    def emit(r):
        cells = []
        for c in cols:
            v = r.get(c, "-")
            cells.append(("%.4f" if c.startswith("mean thickness") else "%.3g") % v if isinstance(v, float) else str(v))
        print("| " + " | ".join(cells) + " |", flush=True)

    for name in a.case or list(CASES):
        pial, white, faces = CASES[name]
        if not os.path.exists(pial):
            print("%s: %s is missing (scripts/fetch-data.sh)" % (name, pial))
            continue
        work = tempfile.mkdtemp(prefix="mesher-")
        env = dict(os.environ, SPDESHAPE_TETGEN_KEEP="1")

        def gm_mesh(out, *extra, env=None):
            cmd = [a.spdeshape, "gm-mesh", "--pial", pial, "--white", white, "-o", out,
                   "--max-volume", str(a.max_volume), *extra] + (["--faces", str(faces)] if faces else [])
            return subprocess.run(cmd, env=env, capture_output=True, text=True, check=True)

        r = gm_mesh(os.path.join(work, "gm.vtu"), env=env)
        kept = re.search(r"TetGen folder kept: (\S+)", r.stderr).group(1)
        rep = json.load(open(os.path.join(work, "gm.json")))
        tet_s = sum(s for n, s in rep["seconds"] if n == "tetrahedralize")
        pts, tf, marks = read_poly(os.path.join(kept, "gm.poly"))
        tp, tt = read_tetgen(kept)
        lam_t = spectrum(a.spdeshape, os.path.join(work, "gm.vtu"), os.path.join(work, "tetgen_spec"))
        th_t, mean_t = thickness(a.spdeshape, os.path.join(work, "gm.vtu"), os.path.join(work, "tetgen_th.vtu"))
        row = dict(case=name, mesher="TetGen -pq1.2a%gYzQF" % a.max_volume, seconds=tet_s, status=0,
                   boundary="kept", vertices=len(tp), tets=len(tt), **quality(tp, tt))
        row["mean thickness (mm)"] = mean_t
        emit(row)
        write_msh(os.path.join(work, "shell.msh"), pts, tf, marks)
        # The yardstick: what TetGen's own looser quality bound (-q1.5) moves.
        loose = os.path.join(work, "gm_q15.vtu")
        gm_mesh(loose, "--radius-edge", "1.5")
        rep15 = json.load(open(os.path.join(work, "gm_q15.json")))
        row = dict(case=name, mesher="TetGen -pq1.5a%gYzQF" % a.max_volume, status=0, boundary="kept",
                   seconds=sum(s for n, s in rep15["seconds"] if n == "tetrahedralize"))
        ml = meshio.read(loose)
        row.update(vertices=len(ml.points), tets=len(ml.cells_dict["tetra"]),
                   **quality(ml.points, ml.cells_dict["tetra"]))
        lam_l = spectrum(a.spdeshape, loose, os.path.join(work, "q15_spec"))
        rel = np.abs(lam_l - lam_t) / lam_t
        row["lambda change (largest / median)"] = "%.2e / %.2e" % (rel.max(), np.median(rel))
        th_l, row["mean thickness (mm)"] = thickness(a.spdeshape, loose, os.path.join(work, "q15_th.vtu"))
        row["thickness change, mm (largest / 99th percentile / median)"] = change(th_t, th_l)
        emit(row)
        for alg, opt, threads, label in [(10, 1, 2, "HXT, optimized"), (10, 0, 2, "HXT, no optimization"),
                                         (1, 1, 1, "Gmsh Delaunay")]:
            s, code, steiner, out, log = gmsh_run(a.gmsh, work, alg, opt, threads, size_max, a.time_limit)
            row = dict(case=name, mesher="gmsh %s (-nt %d)" % (label, threads), seconds=s, status=code,
                       boundary="-" if steiner == 0 else "%d Steiner-point messages" % steiner)
            if out:
                tags, gp, gt = read_msh(out)
                if len(gt) == 0:
                    row["status"] = "%s, no tets written" % code
                    emit(row)
                    continue
                # Gmsh writes 16 significant digits: the surface points come back to 1e-12 of the
                # box (then they are set to the input's), and the tets' boundary faces must be
                # exactly the surface triangles.
                diag = np.linalg.norm(pts.max(0) - pts.min(0))
                same = len(gp) >= len(pts) and np.array_equal(tags[: len(pts)], np.arange(1, len(pts) + 1)) \
                    and np.abs(gp[: len(pts)] - pts).max() <= 1e-12 * diag \
                    and np.array_equal(boundary_faces(gt), np.unique(np.sort(tf, axis=1), axis=0))
                if same:
                    gp[: len(pts)] = pts
                row.update(vertices=len(gp), tets=len(gt), **quality(gp, gt))
                row["boundary"] = "kept" if same else "changed"
                if steiner:
                    row["boundary"] += " (%d Steiner-point messages)" % steiner
                if same:
                    vtu = os.path.join(work, "gmsh_%d_%d.vtu" % (alg, opt))
                    labelled_copy(os.path.join(work, "gm.vtu"), gp, gt, vtu)
                    lam_g = spectrum(a.spdeshape, vtu, os.path.join(work, "gmsh_spec_%d_%d" % (alg, opt)))
                    rel = np.abs(lam_g - lam_t) / lam_t
                    row["lambda change (largest / median)"] = "%.2e / %.2e" % (rel.max(), np.median(rel))
                    th_g, mean_g = thickness(a.spdeshape, vtu, os.path.join(work, "gmsh_th_%d_%d.vtu" % (alg, opt)))
                    row["mean thickness (mm)"] = mean_g
                    row["thickness change, mm (largest / 99th percentile / median)"] = change(th_t, th_g)
            emit(row)
        shutil.rmtree(kept, ignore_errors=True)
        shutil.rmtree(work, ignore_errors=True)
    sys.stdout.flush()


if __name__ == "__main__":
    main()
