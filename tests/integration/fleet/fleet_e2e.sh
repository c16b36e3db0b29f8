#!/usr/bin/env bash
# End-to-end: a real server (embedded PostgreSQL), simulator and 3 agents as separate processes
# at 300x for about five simulated hours. Checks through the REST API that execute tasks
# complete, chains run in order, measurements are stored, a robot starting at 12 % charges, an
# agent killed and restarted comes back, that no process is left over, and audits the end state
# strictly (tests/lib/audit.sh).
set -uo pipefail
BUILD=$1
SRC=$2
WORK=$(mktemp -d /tmp/roomwise-e2e.XXXXXX)
chmod 755 "$WORK"
GRPC=127.0.0.1:50251 HTTP=127.0.0.1:18251 SIM=127.0.0.1:50261
PIDS=()
fail() { echo "FAIL: $*"; tail -30 "$WORK/server.log"; exit 1; }
log() { echo "[$(date +%T)] $*"; }
SUBMITTED="$WORK/submitted.txt"
source "$SRC/tests/lib/stop_pids.sh"
source "$SRC/tests/lib/audit.sh"
use_embedded_db "$WORK/data" 54391  # the server's embedded cluster
cleanup() {
  stop_pids
  [[ ${KEEP_WORK:-0} -eq 1 ]] && echo "work dir kept: $WORK" || rm -rf "$WORK"
}
trap cleanup EXIT
count() { grep -o "\"id\":\"[0-9]*\"" | wc -l; }
api() { curl -sf "http://$HTTP$1"; }

cd "$SRC"
"$BUILD/server/app/roomwise-server" --data-dir "$WORK/data" --embedded-pg-port 54391 \
  --grpc-listen "$GRPC" --http-listen "$HTTP" --speed 300 > "$WORK/server.log" 2>&1 &
PIDS+=($!)
for _ in $(seq 1 300); do api /readyz >/dev/null && break; sleep 0.2; done
api /readyz >/dev/null || fail "server not ready"

"$BUILD/simulator/roomwise-sim" --server "$GRPC" --listen "$SIM" \
  --schedule simulator/worlds/office/door_schedule.yaml --workload-rate 20 --seed 7 \
  --truth-out "$WORK/truth.csv" \
  > "$WORK/sim.log" 2>&1 &
PIDS+=($!)
SIM_PID=$!
# A chain of three points through rooms: it must run in order on one robot.
chain=$(curl -sf -XPOST -H Content-Type:application/json "http://$HTTP/v1/tasks:chain" \
  -d '{"points":[{"x":9.4,"y":12},{"x":15.6,"y":12},{"x":21.9,"y":12}],"priority":4}') \
  || fail "chain submission"
agent() {
  "$BUILD/robot_agent/roomwise-agent" --server "$GRPC" --sim "$SIM" --robot-id "$1" "${@:2}" \
    >> "$WORK/$1.log" 2>&1 &
  PIDS+=($!)
}
# Watch the charging stations' states as the simulator's station nodes report them.
( while true; do api /v1/charging-stations >> "$WORK/stations.log"; echo >> "$WORK/stations.log"; sleep 0.3; done ) &
PIDS+=($!)
agent robot-1 --battery 12
agent robot-2
agent robot-3
AGENT2=${PIDS[-2]}

sleep 20
kill -KILL "$AGENT2" 2>/dev/null
sleep 2
agent robot-2
sleep 40

done_exec=$(api "/v1/tasks?type=TASK_TYPE_EXECUTE&status=TASK_STATUS_RAN_TO_COMPLETION&pageSize=1000" | count)
measurements=$(api "/v1/measurements?pageSize=1000" | count)
# Sent to charge before running out: a charging task held or finished (a loaded machine may not
# finish the 30 simulated minutes of charging inside the window).
charged=$(api "/v1/tasks?type=TASK_TYPE_CHARGING&robotId=robot-1" | count)
connects=$(grep -c "robot robot-2 connected" "$WORK/server.log")
echo "execute tasks completed: $done_exec; measurements: $measurements; robot-1 charges: $charged; robot-2 connections: $connects"
[[ $done_exec -ge 3 ]] || fail "only $done_exec execute tasks completed"
[[ $measurements -ge 10 ]] || fail "only $measurements measurements stored"
[[ $charged -ge 1 ]] || fail "robot-1 (12 % battery) was never sent to charge"
[[ $connects -ge 2 ]] || fail "robot-2 did not reconnect after its restart"

# A station reported charging robot-1 (Reserved, while it drives there, is often too short for
# the 0.3 s poll at 300x to see, so it is reported but not required).
states=$(grep -o '"status":"STATION_STATUS_[A-Z_]*","robotId":"robot-1"' "$WORK/stations.log" | sort -u)
echo "station states with robot-1: $(echo $states)"
echo "$states" | grep -q STATION_STATUS_CHARGING || fail "no station reported charging robot-1"

# Learning: on the slots the fleet measured, the learned possibilities are closer to the
# simulator's ground truth than the prior they started from.
status=$("$BUILD/tools/roomwise-status" --server "$GRPC" --truth "$WORK/truth.csv")
echo "$status"
learned=$(echo "$status" | sed -n 's/.*measured slots \([0-9.]*\), their prior \([0-9.]*\).*/\1/p')
prior=$(echo "$status" | sed -n 's/.*measured slots \([0-9.]*\), their prior \([0-9.]*\).*/\2/p')
[[ -n "$learned" && -n "$prior" ]] || fail "no learned-vs-truth figures: $status"
awk -v l="$learned" -v p="$prior" 'BEGIN { exit !(l < p) }' \
  || fail "learned MAE $learned is not below the prior's $prior"

# The chain submitted at the start: every one of its tasks finished, in order, within the five
# simulated hours (a robot that fails part-way hands the rest back, so the remainder may be
# finished by another robot). Nothing is skipped: an unfinished chain task fails the test.
ids=$(echo "$chain" | grep -o '"id":"[0-9]*"' | grep -o '[0-9]*')
[[ $(echo "$ids" | grep -c .) -eq 3 ]] || fail "the chain submission returned no three ids: $chain"
prev="" robot=""
for id in $ids; do
  t=$(api "/v1/tasks/$id")
  echo "$t" | grep -q TASK_STATUS_RAN_TO_COMPLETION || fail "chain task $id did not finish: $t"
  # As nanoseconds: proto JSON writes 0, 3, 6 or 9 fraction digits, so strings do not compare.
  fin=$(date -u -d "$(echo "$t" | grep -o '"finishTime":"[^"]*"' | cut -d'"' -f4)" +%s%N)
  r=$(echo "$t" | grep -o '"robotId":"[^"]*"')
  [[ -z "$robot" || "$robot" == "$r" ]] || echo "chain continued by $r after $robot"
  robot=$r
  [[ -z "$prev" || "$fin" -ge "$prev" ]] || fail "chain task $id finished before its prerequisite"
  prev=$fin
done

# The strict end-state audit (tests/lib/audit.sh) over every task the test and the simulator's
# workload submitted, chains included: all accounted for, no robot on two assignments, none
# Running without a connected holder, chains in order. The database is the server's embedded
# cluster, read through its socket.
echo "$ids" > "$SUBMITTED"
stop_sim_and_collect "$SIM_PID" "$WORK/sim.log"
workload=$(grep -c "workload: submitted" "$WORK/sim.log")
[[ $workload -ge 1 ]] || fail "the simulator logged no workload submission"
AGENT_LOGS="$WORK/robot-*.log"
audit "$HTTP"
bad=$(check_tokens)
[[ -z $bad ]] || fail "$bad"
echo "audit: $AUDIT_SUBMITTED tasks ($workload workload submissions), $AUDIT_STATUS"

cleanup
trap - EXIT
left=$(pgrep -f "$GRPC" | wc -l)
[[ $left -eq 0 ]] || { echo "FAIL: $left processes left over"; exit 1; }
echo "1 passed, 0 failed"
