#!/usr/bin/env bash
# `spdeshape-bench gp` and GPyTorch's deep GP on the same data, alternating, in one run
# (scripts/bench-gp-peers.py says how the GPyTorch model matches ours). Creates the virtual
# environment target/gpytorch on first use (torch from PyPI pulls its CUDA libraries, about
# 3 GB; torch imports and runs on the CPU with them).
#
#   cargo build --release
#   bash scripts/bench-gp-peers.sh --epochs 60 --runs 3   # run r uses seed r - 1
#
# With --nngp, NN + GP instead: `spdeshape-bench nngp` (PointNet++ and a GAC-GP layer on
# 512-point clouds of a simulated collection) against PyTorch's PointNet++ and a GPyTorch
# GAC-GP layer on the same clouds (scripts/bench-nngp-peers.py).
#
#   bash scripts/bench-gp-peers.sh --nngp --epochs 40 --runs 1
set -euo pipefail
cd "$(dirname "$0")/.."
epochs=30
runs=1
nngp=0
while [ $# -gt 0 ]; do
  case "$1" in
    --epochs) epochs="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --nngp) nngp=1; shift ;;
    *) echo "unknown option $1 (--epochs N, --runs N, --nngp)" >&2; exit 2 ;;
  esac
done
if [ ! -x target/gpytorch/bin/python ]; then
  python3 -m venv target/gpytorch
fi
target/gpytorch/bin/python -m pip install --quiet --disable-pip-version-check \
  numpy==2.4.6 torch==2.15.0 gpytorch==1.15.2
# The system BLAS (what CHOLMOD or a system numpy would load); the peers print their own.
echo "system libblas.so.3: $(readlink -f /usr/lib/x86_64-linux-gnu/libblas.so.3 2>/dev/null || echo none)"
data=$(mktemp -d)
bin=target/release/spdeshape-bench
log=$(mktemp)
trap 'rm -rf "$data" "$log"' EXIT
# Run r uses seed r - 1 for the data and both models' initialization and minibatches.
for r in $(seq 1 "$runs"); do
  seed=$((r - 1))
  echo "== run $r (seed $seed): spdeshape" | tee -a "$log"
  if [ "$nngp" = 1 ]; then
    "$bin" nngp --epochs "$epochs" --seed "$seed" --write-data "$data" | tee -a "$log"
    echo "== run $r (seed $seed): GPyTorch" | tee -a "$log"
    target/gpytorch/bin/python -W ignore scripts/bench-nngp-peers.py "$data" --epochs "$epochs" \
      --seed "$seed" | tee -a "$log"
  else
    "$bin" gp --epochs "$epochs" --seed "$seed" --write-data "$data" | tee -a "$log"
    echo "== run $r (seed $seed): GPyTorch" | tee -a "$log"
    target/gpytorch/bin/python -W ignore scripts/bench-gp-peers.py "$data" --epochs "$epochs" \
      --seed "$seed" | tee -a "$log"
  fi
done
# Summary over the runs: median time per epoch, accuracy mean and spread, and the ratios.
python3 - "$log" <<'PY'
import re, statistics as st, sys
rows = {"spdeshape": [], "GPyTorch": []}
who = None
for line in open(sys.argv[1]):
    m = re.match(r"== run \d+ \(seed \d+\): (\S+)", line)
    if m:
        who = m.group(1)
        rows[who].append({})
    m = re.search(r"time per epoch: median ([\d.]+) s", line)
    if m:
        rows[who][-1]["epoch"] = float(m.group(1))
    m = re.search(r"prediction of \d+ rows \(100 samples\) ([\d.]+) s", line)
    if m:
        rows[who][-1]["predict"] = float(m.group(1))
    m = re.search(r"test accuracy ([\d.]+).*final ELBO per row (-?[\d.]+)", line)
    if m:
        rows[who][-1]["acc"] = float(m.group(1))
        rows[who][-1]["elbo"] = float(m.group(2))
def col(who, k):
    return [r[k] for r in rows[who] if k in r]
print("\n== summary over", len(rows["spdeshape"]), "runs")
for who in rows:
    a, e, t = col(who, "acc"), col(who, "elbo"), col(who, "epoch")
    sd = st.stdev(a) if len(a) > 1 else 0.0
    print(f"{who:10} s/epoch median {st.median(t):.3f} (min {min(t):.3f}, max {max(t):.3f}); "
          f"accuracy {st.mean(a):.4f} +- {sd:.4f} (min {min(a):.4f}, max {max(a):.4f}); "
          f"ELBO per row {st.mean(e):.4f}")
ours, peer = col("spdeshape", "epoch"), col("GPyTorch", "epoch")
ratios = sorted(o / p for o, p in zip(ours, peer))
print("time-per-epoch ratio spdeshape / GPyTorch per run:", " ".join(f"{r:.3f}" for r in ratios),
      f"(median {st.median(ratios):.3f})")
diff = [o["acc"] - p["acc"] for o, p in zip(rows["spdeshape"], rows["GPyTorch"])]
print("accuracy difference spdeshape - GPyTorch per run:", " ".join(f"{d:+.4f}" for d in diff))
PY
