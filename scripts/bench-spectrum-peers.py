#!/usr/bin/env python3
"""The eigensolver against its peers, on the same meshes, in the same run.

Three routes compute the smallest K eigenpairs (null pair included) of K phi = lambda M phi
with the consistent P1 mass matrix:

* ``spdeshape``: ``spdeshape --quiet spectrum MESH -k K-1`` (the whole command: reading,
  assembly, ordering, factorization, Lanczos, the inertia certificate, writing);
* ``libigl``: K from ``igl.cotmatrix`` (negated), M the consistent mass (``igl.massmatrix``
  FULL on triangles; on tets, where libigl has no consistent mass, the P1 formula
  vol/20 (1 + delta_ij) in numpy), ``sksparse.cholmod.cholesky(K - sigma M)`` with METIS,
  and ARPACK's ``eigsh`` in shift-invert mode with that factor as ``OPinv``; run with 1 and
  with 2 BLAS threads, the better counted;
* ``lapy``: ``lapy.Solver(mesh, lump=False, use_cholmod=True).eigs(K)``.

The shift is the same for the peers as ours: sigma = -0.01 |Omega|^(-2/d). Peer times cover
assembly to eigenvectors (their file reading is not counted; ours is). Routes alternate
within each run; every route runs in its own process, whose peak resident memory comes
from ``wait4``. Printed per mesh: each route's median and spread over the runs, peak
memory, the ratio of our time to each peer's (per run, then median and spread) and the
largest relative eigenvalue difference.

Usage (the venv with the peers comes from scripts/bench-spectrum-peers.sh):
    target/peers/bin/python scripts/bench-spectrum-peers.py --cube 52 --mesh gm.vtu --runs 3
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time


def kuhn_cube(n):
    """The unit cube of n^3 cells, each split into the 6 Kuhn tets around its main diagonal:
    the mesh of `spdeshape-bench spectrum` (vertex (i, j, k) is i + (n+1)(j + (n+1)k))."""
    import numpy as np

    s = n + 1
    g = np.arange(s, dtype=np.float64) / n
    z, y, x = np.meshgrid(g, g, g, indexing="ij")
    v = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    i, j, k = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    base = (i + s * (j + s * k)).ravel()
    step = [1, s, s * s]
    tets = []
    for perm in ([0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]):
        a = base
        b = a + step[perm[0]]
        c = b + step[perm[1]]
        d = c + step[perm[2]]
        tets.append(np.stack([a, b, c, d], axis=1))
    t = np.concatenate(tets)
    # Positive orientation (the FEM matrices do not depend on it; LaPy warns otherwise).
    p = v[t]
    vol = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    t[vol < 0, 2], t[vol < 0, 3] = t[vol < 0, 3].copy(), t[vol < 0, 2].copy()
    return v, t


def load(path):
    import meshio
    import numpy as np

    m = meshio.read(path)
    for kind in ("tetra", "triangle"):
        cells = [c.data for c in m.cells if c.type == kind]
        if cells:
            return np.asarray(m.points[:, :3], dtype=np.float64), np.concatenate(cells).astype(np.int64)
    sys.exit(f"{path}: no triangles or tetrahedra")


def consistent_mass_tets(v, t):
    import numpy as np
    import scipy.sparse as sp

    p = v[t]
    vol = np.abs(np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])) / 6
    rows = np.repeat(t, 4, axis=1).ravel()
    cols = np.tile(t, (1, 4)).ravel()
    local = (np.ones((4, 4)) + np.eye(4)) / 20
    vals = (vol[:, None, None] * local[None]).ravel()
    n = len(v)
    return sp.csc_matrix((vals, (rows, cols)), shape=(n, n))


def worker(route, path, k, out):
    """One route in this process; writes the eigenvalues and its seconds to `out`."""
    import numpy as np

    v, e = load(path)
    d = 3 if e.shape[1] == 4 else 2
    # Imports before the clock starts.
    if route == "libigl":
        import igl
        import scipy.sparse.linalg as sla
        from sksparse.cholmod import cholesky
    elif route == "lapy":
        import lapy
    t0 = time.perf_counter()
    if route == "libigl":
        K = (-igl.cotmatrix(v, e)).tocsc()
        if d == 3:
            M = consistent_mass_tets(v, e)
        else:
            M = igl.massmatrix(v, e, igl.MASSMATRIX_TYPE_FULL).tocsc()
        sigma = -0.01 * M.sum() ** (-2.0 / d)
        factor = cholesky((K - sigma * M).tocsc(), ordering_method="metis")
        op = sla.LinearOperator(K.shape, matvec=factor, dtype=np.float64)
        vals, vecs = sla.eigsh(K, k=k, M=M, sigma=sigma, which="LM", OPinv=op)
    elif route == "lapy":
        mesh = lapy.TetMesh(v, e) if d == 3 else lapy.TriaMesh(v, e)
        vals, vecs = lapy.Solver(mesh, lump=False, use_cholmod=True).eigs(k=k)
    else:
        sys.exit(f"unknown route {route}")
    seconds = time.perf_counter() - t0
    with open(out, "w") as f:
        json.dump({"seconds": seconds, "values": sorted(float(x) for x in vals)}, f)


def run_child(cmd, env=None):
    """Runs `cmd`; returns (wall seconds, peak RSS in MiB: ru_maxrss is in KiB)."""
    with tempfile.TemporaryFile() as err:
        t0 = time.perf_counter()
        p = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=err)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
        if p.returncode != 0:
            err.seek(0)
            text = err.read().decode(errors="replace").strip()
            sys.exit(f"{' '.join(map(str, cmd))} failed ({p.returncode}): {text}")
    return wall, usage.ru_maxrss / 1024.0


def spread(xs):
    return f"{statistics.median(xs):.2f} ({min(xs):.2f}-{max(xs):.2f})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    ap.add_argument("--out", help=argparse.SUPPRESS)
    ap.add_argument("--mesh", action="append", default=[], help="a tet or triangle mesh (any file meshio reads)")
    ap.add_argument("--cube", type=int, action="append", default=[], help="a Kuhn cube of N^3 cells")
    ap.add_argument("-k", type=int, default=50, help="eigenpairs, the null pair included (default 50)")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--spdeshape", default="target/release/spdeshape")
    ap.add_argument("--lapy-max-vertices", type=int, default=200_000,
                    help="skip LaPy above this many vertices (it took 123 s at 50k)")
    ap.add_argument("--routes", default="spdeshape,libigl,lapy")
    a = ap.parse_args()
    if a.worker:
        worker(a.worker, a.mesh[0], a.k, a.out)
        return
    import numpy as np

    routes = a.routes.split(",")
    tmp = tempfile.mkdtemp(prefix="spectrum-peers-")
    meshes = []
    for n in a.cube:
        import meshio

        v, t = kuhn_cube(n)
        path = os.path.join(tmp, f"cube{n}.vtu")
        meshio.write(path, meshio.Mesh(v, [("tetra", t)]))
        meshes.append((f"Kuhn cube {n}^3", path))
    meshes += [(os.path.basename(m), m) for m in a.mesh]
    print(f"# {time.strftime('%Y-%m-%d %H:%M')}, {os.cpu_count()} cores, k = {a.k}, {a.runs} runs, routes alternate")
    for name, path in meshes:
        v, e = load(path)
        nv = len(v)
        todo = [r for r in routes if not (r == "lapy" and nv > a.lapy_max_vertices)]
        times = {r: [] for r in todo}
        peaks = {r: [] for r in todo}
        values = {}
        for run in range(a.runs):
            for r in todo:
                if r == "spdeshape":
                    base = os.path.join(tmp, "ours")
                    wall, peak = run_child([a.spdeshape, "--quiet", "spectrum", path, "-k", str(a.k - 1), "-o", base])
                    with open(base + ".tsv") as f:
                        values[r] = [float(l.split("\t")[1]) for l in f.read().splitlines()[1:]]
                    times[r].append(wall)
                    peaks[r].append(peak)
                    continue
                best = None
                for threads in ((1, 2) if r == "libigl" else (2,)):
                    env = dict(os.environ)
                    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
                        env[var] = str(threads)
                    out = os.path.join(tmp, f"{r}.json")
                    _, peak = run_child([sys.executable, __file__, "--worker", r, "--mesh", path,
                                         "-k", str(a.k), "--out", out], env)
                    with open(out) as f:
                        got = json.load(f)
                    if best is None or got["seconds"] < best[0]:
                        best = (got["seconds"], peak, got["values"])
                times[r].append(best[0])
                peaks[r].append(best[1])
                values[r] = best[2]
            print(f"  {name} run {run + 1}: " + ", ".join(f"{r} {times[r][-1]:.2f} s" for r in todo), flush=True)
        print(f"\n## {name}: {nv} vertices, {len(e)} {'tets' if e.shape[1] == 4 else 'triangles'}")
        print("| route | seconds, median (range) | peak MiB | ours / route, median (range) | max rel. eigenvalue difference |")
        print("|---|---|---|---|---|")
        ours = values.get("spdeshape")
        for r in todo:
            ratio = ""
            diff = ""
            if "spdeshape" in times and r != "spdeshape":
                ratio = spread([o / p for o, p in zip(times["spdeshape"], times[r])])
            if ours is not None and r != "spdeshape":
                x, y = np.array(ours), np.array(values[r])
                m = min(len(x), len(y))
                scale = np.maximum(np.abs(y[:m]), 1e-6 * np.abs(y[:m]).max())
                diff = f"{np.max(np.abs(x[:m] - y[:m])[1:] / scale[1:]):.1e}"
            print(f"| {r} | {spread(times[r])} | {max(peaks[r]):.0f} | {ratio} | {diff} |")
        print(flush=True)


if __name__ == "__main__":
    main()
