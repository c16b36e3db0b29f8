#!/usr/bin/env bash
# Fault: PostgreSQL is stopped (pg_ctl stop -m fast) for about 10 s while the fleet runs.
# The server reports not ready (/readyz 503, gRPC health NOT_SERVING), REST calls fail with
# 503 UNAVAILABLE (not 500), it recovers by itself when the database is back, and the agents
# resend the measurements the server could not acknowledge.
source "$(dirname "$0")/lib.sh"
GRPC=127.0.0.1:52352 HTTP=127.0.0.1:18352 SIM=127.0.0.1:52362
[[ -x $HEALTH_PROBE ]] || fail "build roomwise_health_probe first ($HEALTH_PROBE)"
pg_init 52372
start_server a "$GRPC" "$HTTP"
wait_ready "$HTTP" 60 || fail "server not ready"
[[ $(health "$GRPC") == SERVING ]] || fail "gRPC health before the outage: $(health "$GRPC")"
start_sim "$GRPC" "$SIM"
start_agent "$GRPC" "$SIM" outage --count 3
submit_batch "$HTTP" 12
log "submitted $ACCEPTED tasks"
for _ in $(seq 1 60); do
  [[ $(sql "SELECT count(*) FROM measurements") -ge 20 ]] && break
  sleep 0.5
done
# Stop the database while the robots drive: a robot that drives passes doors and measures them,
# so the outage has measurements to lose. (Robots that have all just finished may stand out of
# every door's range for the whole outage and measure nothing; then the check below proves
# nothing and would fail for the wrong reason.)
for _ in $(seq 1 75); do
  [[ $(sql "SELECT count(DISTINCT robot_id) FROM tasks WHERE status='Running'") -ge 3 ]] && break
  sleep 0.2
done
running_at_down=$(sql "SELECT count(DISTINCT robot_id) FROM tasks WHERE status='Running'")
m_before=$(sql "SELECT count(*) FROM measurements")
id_before=$(sql "SELECT coalesce(max(id), 0) FROM measurements")
done_before=$(sql "SELECT count(*) FROM tasks WHERE type='Execute' AND status='RanToCompletion'")
log "before the outage: $m_before measurements, $done_before tasks completed, $running_at_down robots driving"

pg_down
t_down=$(date +%s.%N)
log "PostgreSQL stopped"
for _ in $(seq 1 50); do
  [[ $(http_code "$HTTP" /readyz) == 503 ]] && break
  sleep 0.2
done
t_503=$(date +%s.%N)
code=$(http_code "$HTTP" /readyz)
[[ $code == 503 ]] || fail "/readyz during the outage: $code $(cat "$WORK/body")"
hs=$(health "$GRPC")
[[ $hs == NOT_SERVING ]] || fail "gRPC health during the outage: $hs"
code=$(http_code "$HTTP" "/v1/tasks?pageSize=5")
grep -q '"status":"UNAVAILABLE"' "$WORK/body" && [[ $code == 503 ]] \
  || fail "GET /v1/tasks during the outage: $code $(cat "$WORK/body")"
code=$(curl -s -o "$WORK/body" -w '%{http_code}' --max-time 10 -XPOST -H Content-Type:application/json \
       "http://$HTTP/v1/tasks" -d '{"target":{"x":5,"y":10},"priority":3}')
grep -q '"status":"UNAVAILABLE"' "$WORK/body" && [[ $code == 503 ]] \
  || fail "POST /v1/tasks during the outage: $code $(cat "$WORK/body")"
code_meas=$(http_code "$HTTP" "/v1/measurements?pageSize=5")
[[ $code_meas == 503 ]] || fail "GET /v1/measurements during the outage: $code_meas $(cat "$WORK/body")"
[[ $(http_code "$HTTP" /livez) == 200 ]] || fail "/livez during the outage"
log "outage seen: readyz 503 after $(elapsed "$t_down" "$t_503")s, health $hs, REST 503 UNAVAILABLE"
sleep "$(awk -v a="$t_down" -v now="$(date +%s.%N)" 'BEGIN { d = 10 - (now - a); print (d > 0 ? d : 0) }')"

pg_up
t_up=$(date +%s.%N)
downtime=$(elapsed "$t_down" "$t_up")
log "PostgreSQL started again after ${downtime}s"
wait_ready "$HTTP" 15 || fail "server did not recover within 15 s of the database coming back"
t_ready=$(date +%s.%N)
recovery=$(elapsed "$t_up" "$t_ready")
hs=$(health "$GRPC")
[[ $hs == SERVING ]] || fail "gRPC health after the outage: $hs"
log "ready again ${recovery}s after PostgreSQL came back, health $hs"
for _ in $(seq 1 40); do
  m_after=$(sql "SELECT count(*) FROM measurements")
  [[ $m_after -gt $m_before ]] && break
  sleep 0.5
done
[[ $m_after -gt $m_before ]] || fail "measurements stuck at $m_before after recovery"
# Measurements taken while the database was away reach it later: received well after measured
# (simulated seconds; 20x speed makes the 10 s outage 200 s).
# The agents resend an unacknowledged measurement every 3 s (wall), so all are back within a few
# seconds; a loaded machine gets up to 12 s.
sleep 4
for _ in $(seq 1 16); do
  m_late=$(sql "SELECT count(*) FROM measurements WHERE received_at - measured_at > interval '60 seconds'")
  [[ $m_late -gt 0 ]] && break
  sleep 0.5
done
m_end=$(sql "SELECT count(*) FROM measurements")
submit_batch "$HTTP" 4
log "submitted $ACCEPTED more tasks after recovery"
total=$(wc -l < "$SUBMITTED")
for _ in $(seq 1 60); do
  done_after=$(sql "SELECT count(*) FROM tasks WHERE type='Execute' AND status='RanToCompletion'")
  [[ $done_after -gt $done_before && $done_after -ge $(( total / 2 )) ]] && break
  sleep 0.5
done
[[ $done_after -gt $done_before ]] || fail "no task completed after recovery"
if [[ $m_late -eq 0 ]]; then
  echo "measurements stored after the outage (id, robot, door, measured_at, received_at - measured_at):"
  sql "SELECT id, robot_id, door_id, measured_at, received_at - measured_at FROM measurements
       WHERE id > $id_before ORDER BY id" | head -40
  for f in "$WORK"/agent-*.log; do echo "--- $f"; grep -v "server rejected\|Is the server running" "$f" | tail -15; done
  fail "no measurement taken during the outage was stored afterwards ($running_at_down robots were driving when it began)"
fi
audit "$HTTP"
echo "FIGURES db_outage: submitted=$total completed_before=$done_before completed_at_end=$done_after db_down_s=$downtime readyz_503_after_s=$(elapsed "$t_down" "$t_503") recovery_s=$recovery measurements_before=$m_before measurements_after=$m_end resent_late=$m_late robots_driving_at_down=$running_at_down lease_expiries=$(grep -c 'lease expired' "$WORK/server-a.log") stale_results=$(grep -c "not applied" "$WORK/server-a.log") results_stored_on_retry=$(grep -c "stored on a retry" "$WORK/server-a.log") statuses='$AUDIT_STATUS'"
finish 52352 18352 52362
echo "1 passed, 0 failed"
