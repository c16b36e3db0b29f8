#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (tests/fuzz is its own CMake project) and runs each
# for SECONDS on its seed corpus. Fails on any crash, leak, UB or timeout, and when clang or
# libFuzzer is missing: `make test` must never skip this silently.
#
#   tests/fuzz/run.sh BUILD_DIR SECONDS [TARGET...]
#
# Seeds: tests/fuzz/corpus/<target>/ (committed: hand-written seeds and every crash input found,
# kept as regressions) plus, for building_loader, the real fixtures joined by make_corpus.sh.
# New inputs libFuzzer finds go to BUILD_DIR/corpus/<target>/, never into the source tree; crash
# inputs to BUILD_DIR/artifacts/.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:?usage: run.sh BUILD_DIR SECONDS [TARGET...]}
seconds=${2:?usage: run.sh BUILD_DIR SECONDS [TARGET...]}
shift 2
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(gateway_translate list_query building_loader pgm)

cxx=${ROOMWISE_FUZZ_CXX:-clang++-14}
if ! command -v "$cxx" >/dev/null 2>&1; then
  echo "fuzz: $cxx not found: run scripts/install-deps (clang-14, libfuzzer-14-dev)" >&2
  exit 1
fi

if [[ ! -f "$build/build.ninja" ]]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" >"$build.configure.log" 2>&1 ||
    { cat "$build.configure.log" >&2; exit 1; }
fi
ninja -C "$build" -j "${JOBS:-$(nproc)}" >"$build/build.log" 2>&1 || { tail -50 "$build/build.log" >&2; exit 1; }

"$here/make_corpus.sh" "$build/seeds/building_loader"

mkdir -p "$build/artifacts"
summary=()
status=0
for t in "${targets[@]}"; do
  exe="$build/${t}_fuzzer"
  work="$build/corpus/$t"
  mkdir -p "$work"
  seeds=("$here/corpus/$t")
  [[ -d "$build/seeds/$t" ]] && seeds+=("$build/seeds/$t")
  log="$build/$t.log"
  # The first folder receives new inputs; the seed folders are only read.
  if "$exe" "$work" "${seeds[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=131072 -print_final_stats=1 -artifact_prefix="$build/artifacts/${t}-" \
       >"$log" 2>&1; then
    result=ok
  else
    result=FAILED
    status=1
    grep -E "ERROR: |SUMMARY: |runtime error|Test unit written" "$log" >&2 || tail -30 "$log" >&2
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
  summary+=("$(printf '%-20s %-7s %8s s %10s runs %7s exec/s %6s edges' "$t" "$result" "$seconds" \
    "${runs:-?}" "${speed:-?}" "${cov:-?}")")
done
printf '%s\n' "${summary[@]}"
exit $status
