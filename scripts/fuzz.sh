#!/usr/bin/env bash
# Builds every fuzz target in fuzz/ with libFuzzer's coverage instrumentation and runs each
# for SECONDS, then prints one line per target: executions, coverage at the start and at
# the end, and what it found. Exits non-zero when any target crashed, hung or ran out of
# memory; the input that did it is kept under target/fuzz/artifacts/TARGET/.
#
#   scripts/fuzz.sh SECONDS [TARGET...]
#
# The instrumentation flags are those `cargo fuzz build --sanitizer none` passes, given to
# cargo directly so that the stable toolchain needs nothing else installed. Corpora live in
# target/fuzz/corpus/TARGET (kept between runs), seeded from the test data of each format.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:?usage: scripts/fuzz.sh SECONDS [TARGET...]}
shift
host=$(rustc -vV | sed -n 's/^host: //p')
out=target/fuzz
export CARGO_TARGET_DIR="$PWD/$out/build"
# Coverage counters, value profiles for comparisons, and the checks a debug build makes.
export RUSTFLAGS="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
-Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
-Cllvm-args=-sanitizer-coverage-trace-compares --cfg fuzzing -Cdebug-assertions -Coverflow-checks"
cargo build --quiet --release --manifest-path fuzz/Cargo.toml --target "$host" --bins
bin="$CARGO_TARGET_DIR/$host/release"

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  mapfile -t targets < <(sed -n 's/^name = "\(.*\)"$/\1/p' fuzz/Cargo.toml | grep -v '^spdeshape-fuzz$')
fi

# Seeds: the repository's files of each parser's format (a few small ones each).
seeds() {
  case "$1" in
    off) find tests/data -name '*.off' ;;
    obj) find tests/data -name '*.obj' ;;
    ply) find tests/data -name '*.ply' ;;
    stl) find tests/data -name '*.stl' ;;
    vtk) find tests/data -name '*.vtk' ;;
    vtu) find tests/data -name '*.vtu' ;;
    medit) find tests/data -name '*.mesh' ;;
    tetgen_node) find tests/data -name '*.node' ;;
    gifti) find tests/data -name '*.gii' ;;
    xyz) find tests/data -name '*.xyz' ;;
    npy) find tests/data -name '*.npy' ;;
    tsv) find tests/data -name '*.tsv' ;;
    *) true ;;
  esac | while read -r f; do
    [ "$(stat -c %s "$f")" -le 200000 ] && echo "$f"
  done | head -n 20
}

printf '%-20s %12s %9s %9s %7s  %s\n' target executions cov_start cov_end new result
status=0
for t in "${targets[@]}"; do
  corpus="$out/corpus/$t"
  art="$out/artifacts/$t"
  mkdir -p "$corpus" "$art"
  { seeds "$t" || true; } | while read -r f; do cp -n "$f" "$corpus/" 2>/dev/null || true; done
  log="$out/$t.log"
  set +e
  "$bin/$t" "$corpus" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$art/" >"$log" 2>&1
  code=$?
  set -e
  # libFuzzer's status lines: "#N<tab>INITED cov: C ...", ..., "#N<tab>DONE cov: C ...".
  start=$( (grep -m1 -E '^#[0-9]+[[:space:]]+INITED' "$log" || true) | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
  end=$( (grep -E '^#[0-9]+[[:space:]]' "$log" || true) | tail -n1 | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
  start=${start:-0}; end=${end:-0}; runs=${runs:-0}
  if [ $code -eq 0 ]; then
    result=ok
  else
    status=1
    result="FAILED (exit $code; input in $art, log in $log)"
    grep -m3 -E 'panicked|ERROR: libFuzzer|deadly signal|timeout' "$log" | sed 's/^/    /' >&2 || true
  fi
  printf '%-20s %12s %9s %9s %7s  %s\n' "$t" "$runs" "$start" "$end" "$((end - start))" "$result"
done
exit $status
