#!/usr/bin/env bash
# roomwise-eval --engine fast (docs/evaluation.md, "Fast engine"): one process, no ports, so
# label unit. Two short days of 2 robots, aware and blind and a sweep value: every run writes a
# results document of mode "fast" that tools/roomwise_eval_report.py reads (a row per strategy),
# the same seed gives the same document twice (the second time with two runs at once, --jobs 2),
# and the progress has a line per run.
set -euo pipefail
BUILD=$1 SRC=$2
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
cd "$SRC"
run() {
  scripts/roomwise-eval --engine fast --build-dir "$BUILD" --seeds 1 --days 2 --same-weekday \
    --day-hours 0.5 --robots 2 --rate 30 --strategies aware,blind --sweep 20 --out "$1" "${@:2}" > "$1.log" 2>&1
}
run "$OUT/a"
run "$OUT/b" --jobs 2
fail() { echo "eval_fast_test: $*"; cat "$OUT/a.log"; exit 1; }
for s in aware blind sweep-p20; do
  f=$OUT/a/results/$s-s1.json
  [[ -s "$f" ]] || fail "no results document for $s"
  grep -q '"mode": "fast"' "$f" || fail "$s: mode is not fast"
  grep -q '"execute_completed"' "$f" || fail "$s: no metrics"
  cmp -s "$f" "$OUT/b/results/$s-s1.json" || fail "$s: the same seed gave another document (--jobs 2)"
  grep -q "^| $s | 1 |" "$OUT/a/results.md" || fail "$s: no row in the report"
done
[[ $(grep -c "roomwise-whatif: run [0-9]*/3 done" "$OUT/a.log") == 3 ]] || fail "not a progress line per run"
[[ $(grep -c "roomwise-whatif: run [0-9]*/3 done" "$OUT/b.log") == 3 ]] || fail "not a progress line per run (--jobs 2)"
[[ $(cut -f1-3 "$OUT/a/timings.tsv") == $(cut -f1-3 "$OUT/b/timings.tsv") ]] || fail "timings rows in another order with --jobs 2"
grep -q "about [0-9]* s left" "$OUT/a.log" || fail "no time-left estimate"
# Blind's document carries roomwise-eval's blind weights (possibility 0 is left out, as in proto JSON).
grep -q '"gatherEnabled"' "$OUT/a/results/blind-s1.json" && fail "blind gathers"
echo "eval_fast_test: ok"
