"""The peer of `spdeshape-bench stats`: MNE-Python's TFCE permutation test on the same data.

    ./target/release/spdeshape-bench stats --peer target/bench-stats
    target/pyenv/bin/python scripts/bench-stats-peers.py target/bench-stats --dh DH --permutations 50

reads y.npy (subjects x vertices), faces.npy and group.npy that the benchmark wrote, runs
mne.stats.permutation_cluster_test on the two groups (a two-sample t, as our model without
covariates: MNE's test has no covariates) with TFCE (start = step = DH, H = 2, E = 1,
vertex-count extents, two-sided) and prints the seconds per permutation, the BLAS numpy
uses and the thread count. Its TFCE of the observed t is checked against ours (tfce0.npy).
"""
import argparse
import os
import time

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--dh", type=float, required=True)
    ap.add_argument("--permutations", type=int, default=50)
    ap.add_argument("--jobs", type=int, default=os.cpu_count())
    a = ap.parse_args()
    import mne
    from mne.stats import permutation_cluster_test, ttest_ind_no_p
    from mne.stats.cluster_level import _find_clusters

    y = np.load(os.path.join(a.dir, "y.npy"))
    faces = np.load(os.path.join(a.dir, "faces.npy")).astype(int)
    group = np.load(os.path.join(a.dir, "group.npy")).ravel() > 0.5
    ours = np.load(os.path.join(a.dir, "tfce0.npy")).ravel()
    adj = mne.spatial_tris_adjacency(faces)
    thr = dict(start=a.dh, step=a.dh, h_power=2.0, e_power=1.0)
    # The observed map's TFCE, against ours (pooled-variance t, both signs).
    t = ttest_ind_no_p(y[group], y[~group])
    _, pos = _find_clusters(t, thr, tail=1, adjacency=adj.tocoo())
    _, neg = _find_clusters(-t, thr, tail=1, adjacency=adj.tocoo())
    theirs = np.where(t > 0, pos, -neg)
    err = np.max(np.abs(theirs - ours)) / np.max(np.abs(ours))
    try:
        from threadpoolctl import threadpool_info

        blas = ", ".join(f"{i['internal_api']} {i.get('version')}" for i in threadpool_info())
    except ImportError:
        blas = "threadpoolctl not installed"
    t0 = time.perf_counter()
    permutation_cluster_test(
        [y[group], y[~group]],
        threshold=thr,
        n_permutations=a.permutations,
        adjacency=adj,
        stat_fun=ttest_ind_no_p,
        tail=0,
        n_jobs=a.jobs,
        seed=0,
        out_type="mask",
        verbose=False,
    )
    secs = time.perf_counter() - t0
    print(
        f"MNE-Python {mne.__version__}: {a.permutations} permutations in {secs:.2f} s "
        f"({1e3 * secs / a.permutations:.1f} ms per permutation; 5000 would take "
        f"{5 * secs / a.permutations * 1000:.0f} s), n_jobs {a.jobs}, numpy {np.__version__} on {blas}; "
        f"its TFCE of the observed t against ours: max relative difference {err:.2e}"
    )


if __name__ == "__main__":
    main()
