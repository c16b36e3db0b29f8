#!/usr/bin/env bash
# A short evaluation (3 robots, one 3-hour day at 600x, more work than they can do, 4 strategies)
# on a schedule where many rooms are mostly closed. Asserts only what holds whatever the noise: every strategy completes,
# results and exe_rs rows are written, the report has a row per strategy, every completed task
# has the robots' odometry (distance and energy > 0 in total), and the oracle is not worse than
# blind on first-attempt success.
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
# The run's totals: the metrics object's own keys (indented 4 in the result), not per_day's.
num() { grep -o "^    \"$2\": [0-9.e+-]*" "$OUT/results/$1-s1.json" | grep -o '[0-9.e+-]*$'; }
for s in aware blind nearest oracle; do
  f=$OUT/results/$s-s1.json
  [[ -s "$f" ]] || { echo "FAIL: no result for $s"; exit 1; }
  grep -q '"exe_rs_id": [1-9]' "$f" || { echo "FAIL: no exe_rs row for $s"; exit 1; }
  grep -qE "^\| $s( \(left out\))? \|" "$OUT/results.md" || { echo "FAIL: $s missing from the report"; exit 1; }
  grep -q '"per_day"' "$f" && grep -q '"mae_working_hours_by_weekday"' "$f" \
    || { echo "FAIL: $s: no per-day metrics or per-weekday MAE in the result"; exit 1; }
  # Odometry: every completed task carries what the robots reported driving for it.
  completed=$(num "$s" execute_completed) with_odometry=$(num "$s" completed_with_odometry)
  [[ "$completed" -gt 0 && "$with_odometry" == "$completed" ]] \
    || { echo "FAIL: $s: $with_odometry of $completed completed tasks have odometry"; exit 1; }
  awk -v d="$(num "$s" fleet_distance_m)" -v e="$(num "$s" fleet_energy_pct)" -v n="$(num "$s" completed_with_distance)" \
    'BEGIN { exit !(d > 0 && e > 0 && n > 0) }' \
    || { echo "FAIL: $s: no distance or energy reported"; exit 1; }
done
for svg in first_attempt_success completion_time learning_curve distance_per_completed; do
  grep -q "<svg" "$OUT/$svg.svg" || { echo "FAIL: plot $svg missing"; exit 1; }
done
oracle=$(num oracle first_attempt_success) blind=$(num blind first_attempt_success)
echo "first-attempt success: oracle $oracle, blind $blind"
awk -v o="$oracle" -v b="$blind" 'BEGIN { exit !(o >= b) }' \
  || { echo "FAIL: the oracle ($oracle) is worse than blind ($blind)"; exit 1; }
echo "1 passed, 0 failed"
