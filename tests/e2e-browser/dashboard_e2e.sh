#!/usr/bin/env bash
# Real-browser test of the dashboard: a server (embedded PostgreSQL, --truth-file), the simulator
# and 2 agents at 120x on their own ports, then dashboard_test.mjs in Debian's chromium through
# playwright-core. Exit 77 (skipped) when chromium, node/npm, playwright-core or the built
# dashboard is missing. Screenshot: <build>/tests/e2e-browser/dashboard.png (and docs/dashboard.png
# when ROOMWISE_UPDATE_SCREENSHOT=1).
#   dashboard_e2e.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
BUILD=$1
SRC=$2
HERE=$(cd "$(dirname "$0")" && pwd)
OUT=$BUILD/tests/e2e-browser
CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
skip() { echo "SKIP: $*"; exit 77; }

[[ -x "$CHROMIUM" ]] || skip "no chromium at $CHROMIUM (apt-get install chromium)"
command -v node >/dev/null || skip "node is not installed"
[[ -f "$BUILD/web/dist/index.html" ]] || skip "the dashboard was not built ($BUILD/web/dist/index.html missing: npm?)"
mkdir -p "$OUT/npm"
if ! cmp -s "$HERE/package-lock.json" "$OUT/npm/package-lock.json" || [[ ! -d "$OUT/npm/node_modules/playwright-core" ]]; then
  command -v npm >/dev/null || skip "npm is not installed (needed for playwright-core)"
  cp "$HERE/package.json" "$HERE/package-lock.json" "$OUT/npm/"
  (cd "$OUT/npm" && npm ci --no-audit --no-fund --loglevel=error) || skip "npm ci (playwright-core) failed"
fi
cp "$HERE/dashboard_test.mjs" "$OUT/npm/"

WORK=$(mktemp -d /tmp/roomwise-browser.XXXXXX)
chmod 755 "$WORK"
GRPC=127.0.0.1:50351 HTTP=127.0.0.1:18351 SIM=127.0.0.1:50361
PIDS=()
source "$SRC/tests/lib/stop_pids.sh"
cleanup() {
  stop_pids
  rm -rf "$WORK"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; tail -30 "$WORK/server.log"; exit 1; }
log() { echo "[$(date +%T)] $*"; }
api() { curl -sf "http://$HTTP$1"; }
SUBMITTED="$WORK/submitted.txt"
source "$SRC/tests/lib/audit.sh"
use_embedded_db "$WORK/data" 54393

cd "$SRC"
"$BUILD/server/app/roomwise-server" --data-dir "$WORK/data" --embedded-pg-port 54393 \
  --grpc-listen "$GRPC" --http-listen "$HTTP" --speed 120 --truth-file "$WORK/truth.csv" \
  > "$WORK/server.log" 2>&1 &
PIDS+=($!)
for _ in $(seq 1 300); do api /readyz >/dev/null && break; sleep 0.2; done
api /readyz >/dev/null || fail "server not ready"
"$BUILD/simulator/roomwise-sim" --server "$GRPC" --listen "$SIM" \
  --schedule simulator/worlds/office/door_schedule.yaml --workload-rate 20 --seed 3 \
  --truth-out "$WORK/truth.csv" > "$WORK/sim.log" 2>&1 &
PIDS+=($!)
SIM_PID=$!
sleep 1
for i in 1 2; do
  "$BUILD/robot_agent/roomwise-agent" --server "$GRPC" --sim "$SIM" --robot-id "robot-$i" \
    > "$WORK/agent-$i.log" 2>&1 &
  PIDS+=($!)
done
for _ in $(seq 1 100); do api /truth.json >/dev/null && break; sleep 0.1; done
api /truth.json >/dev/null || fail "/truth.json not served"

(cd "$OUT/npm" && CHROMIUM="$CHROMIUM" timeout 150 node dashboard_test.mjs "http://$HTTP" \
  "$OUT/dashboard.png" "$WORK/chromium-profile") | tee "$WORK/browser.log"
[[ ${PIPESTATUS[0]} -eq 0 ]] || fail "browser test"

metrics=$(api /metrics) || fail "/metrics"
echo "$metrics" | grep -E '^roomwise_(connected_robots|event_streams|tasks\{)' | head -20
echo "$metrics" | grep -Eq '^roomwise_tasks\{status="[A-Za-z]+",type="Execute"\} [1-9]' \
  || fail "/metrics has no execute task counts"
# The end state, strictly (tests/lib/audit.sh), over every task the workload submitted.
sed -n 's/^submitted task ids: //p' "$WORK/browser.log" | tr ' ' '\n' | grep . > "$SUBMITTED"
[[ $(wc -l < "$SUBMITTED") -eq 2 ]] || fail "the browser test named no two submitted tasks"
stop_sim_and_collect "$SIM_PID" "$WORK/sim.log"
audit "$HTTP"
if [[ "${ROOMWISE_UPDATE_SCREENSHOT:-0}" == 1 ]]; then
  cp "$OUT/dashboard.png" "$SRC/docs/dashboard.png" && echo "updated docs/dashboard.png"
fi
echo "PASS"
