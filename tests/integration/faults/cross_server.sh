#!/usr/bin/env bash
# Cross-server freshness (issue 19 item 2): two servers on one database, robots only on server
# a, work submitted only to server b, while b imports door history (about 2,000 readings a
# second, writes that change nothing an allocation reads). Server a shares one snapshot among
# its robots for up to 60 s of wall time (--snapshot-max-age-ms 60000) and its robots neither
# gather nor charge, so nothing of a's own invalidates that snapshot while they are idle: b's
# task reaches a's robots at once only through the change notifications (migration 0009,
# db::ChangeListener). Each probe is submitted when a's robots have been idle for 3 s and must
# be handed out within 10 s (one idle retry is about 2 s); without the listener it waits for the
# snapshot to age out.
source "$(dirname "$0")/lib.sh"
GRPC_A=127.0.0.1:52357 HTTP_A=127.0.0.1:18357 GRPC_B=127.0.0.1:52358 HTTP_B=127.0.0.1:18358
SIM=127.0.0.1:52367
PROBES=5 LIMIT_S=10
pg_init 52377
start_server a "$GRPC_A" "$HTTP_A" --snapshot-max-age-ms 60000
start_server b "$GRPC_B" "$HTTP_B" --snapshot-max-age-ms 60000
wait_ready "$HTTP_A" 60 || fail "server a not ready"
wait_ready "$HTTP_B" 60 || fail "server b not ready"
# No gather trips (a's own task writes) and no charging while idle.
weights=$(api "$HTTP_A" /v1/weights) || fail "GET /v1/weights"
weights=$(echo "$weights" | sed 's/"gatherEnabled":true/"gatherEnabled":false/')
echo "$weights" | grep -q '"gatherEnabled":true' && fail "could not turn gathering off"
curl -sf --max-time 5 -XPUT -H Content-Type:application/json "http://$HTTP_A/v1/weights" \
  -d "$weights" > /dev/null || fail "PUT /v1/weights"
start_sim "$GRPC_A" "$SIM"
start_agent "$GRPC_A" "$SIM" near --count 4
for _ in $(seq 1 100); do
  [[ $(api "$HTTP_A" /v1/robots | grep -o '"connected":true' | wc -l) -ge 4 ]] && break
  sleep 0.2
done
[[ $(api "$HTTP_A" /v1/robots | grep -o '"connected":true' | wc -l) -ge 4 ]] || fail "robots not connected to a"

# The load on b: door history imports, 500 readings per call, as fast as b takes them.
import_load() {
  local n=0 body i
  while :; do
    body='{"source":"load","readings":['
    for ((i = 0; i < 500; i++)); do
      body+="{\"id\":\"$n-$i\",\"doorId\":$(( i % 16 + 1 )),\"measuredAt\":\"2026-01-05T$(printf '%02d' $(( 8 + i % 10 ))):$(printf '%02d' $(( i % 60 ))):00Z\",\"open\":$([[ $((i % 3)) -eq 0 ]] && echo false || echo true)},"
    done
    body="${body%,}]}"
    curl -s --max-time 5 -XPOST -H Content-Type:application/json \
      "http://$HTTP_B/v1/measurements:import" -d "$body" >> "$WORK/import.log" || true
    echo >> "$WORK/import.log"
    n=$((n + 1))
  done
}
import_load &
PIDS+=($!)

busy() { sql "SELECT count(*) FROM tasks WHERE status IN ('Pending','Running')"; }
latencies=()
for probe in $(seq 1 "$PROBES"); do
  for _ in $(seq 1 300); do [[ $(busy) -eq 0 ]] && break; sleep 0.1; done
  [[ $(busy) -eq 0 ]] || fail "probe $probe: a's robots did not finish the earlier probes"
  sleep 3
  t=${TARGETS[$(( probe % 5 ))]}
  submit "$HTTP_B" ${t% *} ${t#* } 3 || fail "probe $probe: server b refused the task"
  id=$(tail -1 "$SUBMITTED")
  t0=$(date +%s.%N)
  status=Pending
  for _ in $(seq 1 300); do  # at most about 30 s
    status=$(sql "SELECT status FROM tasks WHERE id = $id")
    [[ $status == Pending ]] || break
    sleep 0.1
  done
  waited=$(elapsed "$t0" "$(date +%s.%N)")
  robot=$(sql "SELECT robot_id FROM tasks WHERE id = $id")
  log "probe $probe: task $id submitted to b, $status by $robot on a after $waited s"
  latencies+=("$waited")
  awk -v w="$waited" -v l="$LIMIT_S" 'BEGIN { exit !(w + 0 <= l + 0) }' \
    || fail "probe $probe: b's task reached a's idle robots only after $waited s (limit $LIMIT_S s; a's snapshot may be 60 s old)"
done
imported=$(sql "SELECT count(*) FROM measurements WHERE source = 'load'")
[[ $imported -ge 1000 ]] || fail "the import load stored only $imported readings"
handed=$(grep -c "robot near-[0-9] <- " "$WORK/server-a.log")
[[ $handed -ge $PROBES ]] || fail "server a handed out $handed tasks, expected at least $PROBES"
audit "$HTTP_A"
max=$(printf '%s\n' "${latencies[@]}" | sort -g | tail -1)
echo "FIGURES cross_server: probes=$PROBES max_wait_s=$max waits='${latencies[*]}' imported=$imported handouts_a=$handed statuses='$AUDIT_STATUS'"
finish 52357 18357 52358 18358 52367
echo "1 passed, 0 failed"
