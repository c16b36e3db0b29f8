#!/usr/bin/env bash
# A short evaluation (3 robots, one 3-hour day at 600x, more work than they can do, 4 strategies)
# on a schedule where many rooms are mostly closed. Asserts only what holds whatever the noise: every strategy completes,
# results and exe_rs rows are written, the report has a row per strategy, and the oracle is not
# worse than blind on first-attempt success.
set -uo pipefail
BUILD=$1
SRC=$2
OUT=$(mktemp -d /tmp/roomwise-eval-test.XXXXXX)
chmod 755 "$OUT"
trap 'rm -rf "$OUT"' EXIT
cd "$SRC"
scripts/roomwise-eval --build-dir "$BUILD" --days 1 --robots 3 --speed 600 --day-hours 3 \
  --rate 120 --schedule tests/data/often_closed_schedule.yaml --out "$OUT" --base-port 52700 \
  > "$OUT/eval.log" 2>&1 || { tail -30 "$OUT/eval.log"; echo "FAIL: roomwise-eval failed"; exit 1; }
tail -8 "$OUT/eval.log"
for s in aware blind nearest oracle; do
  f=$OUT/results/$s.json
  [[ -s "$f" ]] || { echo "FAIL: no result for $s"; exit 1; }
  grep -q '"exe_rs_id": [1-9]' "$f" || { echo "FAIL: no exe_rs row for $s"; exit 1; }
  grep -q "^| $s |" "$OUT/results.md" || { echo "FAIL: $s missing from the report"; exit 1; }
done
for svg in first_attempt_success completion_time learning_curve; do
  grep -q "<svg" "$OUT/$svg.svg" || { echo "FAIL: plot $svg missing"; exit 1; }
done
share() { grep -o '"first_attempt_success": [0-9.]*' "$OUT/results/$1.json" | grep -o '[0-9.]*$'; }
oracle=$(share oracle) blind=$(share blind)
echo "first-attempt success: oracle $oracle, blind $blind"
awk -v o="$oracle" -v b="$blind" 'BEGIN { exit !(o >= b) }' \
  || { echo "FAIL: the oracle ($oracle) is worse than blind ($blind)"; exit 1; }
echo "1 passed, 0 failed"
