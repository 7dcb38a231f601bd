#!/usr/bin/env python3
"""The cost of calling spdeshape from Python, beside LaPy on the same mesh in the same run.

    python scripts/bench-python.py [MESH] [-k 50] [--repeats 3] [--spdeshape target/release/spdeshape-bench]

MESH defaults to bench-data/pycortex_S1/pia_lh.gii (152,893 vertices; scripts/fetch-data.sh).
Install the package in release mode first (`pip install .`) and LaPy (`pip install lapy`).

Prints, per repetition and as medians: the wall time of `spdeshape.eigenpairs` in Python,
the Rust time inside it (assembly and eigensolve, `info["rust_seconds"]`), the overhead of
the call (wall minus Rust: reading the arrays, building the mesh, returning numpy) and its
share of the Rust time, and LaPy's `Solver(mesh).eigs(k)` on the same mesh. With
`--spdeshape`, also `spdeshape-bench spectrum` on the file, for the time without
Python at all.
"""

import argparse
import pathlib
import platform
import statistics
import subprocess
import time

import numpy as np

import spdeshape as sd

p = argparse.ArgumentParser()
p.add_argument("mesh", nargs="?", default="bench-data/pycortex_S1/pia_lh.gii")
p.add_argument("-k", type=int, default=50, help="eigenpairs, the null one included (as LaPy counts)")
p.add_argument("--repeats", type=int, default=3)
p.add_argument("--spdeshape", help="the spdeshape-bench binary, to run `spdeshape-bench spectrum` on the file too")
p.add_argument("--no-lapy", action="store_true")
a = p.parse_args()

mesh = sd.read(a.mesh)
print(f"{a.mesh}: {mesh.n_vertices} vertices, {mesh.cells.shape[0]} cells; k = {a.k}")
print(f"python {platform.python_version()}, numpy {np.__version__}, spdeshape {sd.__version__}")

rows = []
for r in range(a.repeats):
    t = time.perf_counter()
    evals, evecs, info = sd.eigenpairs(mesh, a.k, return_info=True)
    wall = time.perf_counter() - t
    rust = info["rust_seconds"]
    rows.append((wall, rust, info["convert_seconds"]))
    print(
        f"  run {r + 1}: python call {wall:.3f} s, rust {rust:.3f} s, overhead {wall - rust:.3f} s "
        f"({100 * (wall - rust) / rust:.2f} %; array conversion {info['convert_seconds']:.3f} s), "
        f"max residual {info['max_residual']:.1e}"
    )
wall = statistics.median(x[0] for x in rows)
rust = statistics.median(x[1] for x in rows)
over = statistics.median(x[0] - x[1] for x in rows)
print(f"spdeshape (median)   python call {wall:.3f} s, rust {rust:.3f} s, overhead {over:.3f} s = {100 * over / rust:.2f} % of the rust time")

if not a.no_lapy:
    import lapy

    times = []
    for r in range(a.repeats):
        t = time.perf_counter()
        tria = lapy.TriaMesh(mesh.vertices, mesh.faces) if mesh.faces is not None else lapy.TetMesh(mesh.vertices, mesh.tets)
        le, _ = lapy.Solver(tria).eigs(k=a.k)
        times.append(time.perf_counter() - t)
        print(f"  lapy run {r + 1}: {times[-1]:.3f} s")
    lt = statistics.median(times)
    d = np.abs(evals[1:] - le[1:]) / np.abs(le[1:])
    print(f"lapy {lapy.__version__} (median)  {lt:.3f} s; spdeshape/lapy = {wall / lt:.3f}; max relative eigenvalue difference {d.max():.1e}")

if a.spdeshape:
    out = subprocess.run(
        [a.spdeshape, "spectrum", "--no-cube", "--surface", a.mesh, "-k", str(a.k - 1)],
        check=True, capture_output=True, text=True,
    ).stdout
    print("spdeshape-bench spectrum (no Python):")
    for line in out.splitlines():
        if "total" in line or "assembly" in line or "vertices" in line:
            print("  " + line.strip())
