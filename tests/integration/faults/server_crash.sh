#!/usr/bin/env bash
# Fault: the server is killed with SIGKILL mid-work and restarted on the same (external)
# PostgreSQL. Agents reconnect with back-off and tasks continue; no task is lost or duplicated.
source "$(dirname "$0")/lib.sh"
GRPC=127.0.0.1:52351 HTTP=127.0.0.1:18351 SIM=127.0.0.1:52361
pg_init 52371
start_server a "$GRPC" "$HTTP"
wait_ready "$HTTP" 60 || fail "server not ready"
start_sim "$GRPC" "$SIM"
start_agent "$GRPC" "$SIM" crash --count 3
submit_batch "$HTTP" 15
log "submitted $ACCEPTED tasks"
for _ in $(seq 1 40); do
  running=$(sql "SELECT count(*) FROM tasks WHERE status='Running' AND type='Execute'")
  [[ $running -ge 2 ]] && break
  sleep 0.5
done
sleep 2
done_before=$(sql "SELECT count(*) FROM tasks WHERE type='Execute' AND status='RanToCompletion'")
running_before=$(sql "SELECT count(*) FROM tasks WHERE status='Running'")
log "before the crash: $done_before completed, $running_before running"
[[ $running_before -ge 1 ]] || fail "nothing was running when the server was to be killed"

kill -KILL "$SERVER_PID_a"
wait "$SERVER_PID_a" 2>/dev/null
t_kill=$(date +%s.%N)
log "server killed (SIGKILL)"
submit "$HTTP" 5 10 3 && fail "a task was accepted while the server was down"
sleep 3
start_server a "$GRPC" "$HTTP"
wait_ready "$HTTP" 60 || fail "restarted server not ready"
t_ready=$(date +%s.%N)
for _ in $(seq 1 100); do
  n=$(grep -c "robot crash-[0-9] connected" "$WORK/server-a.log")
  [[ $n -ge 6 ]] && break
  sleep 0.2
done
t_reconnected=$(date +%s.%N)
[[ $n -ge 6 ]] || fail "only $((n - 3)) of 3 robots reconnected after the restart"
downtime=$(awk -v a="$t_kill" -v b="$t_ready" 'BEGIN { printf "%.1f", b - a }')
reconnect=$(awk -v a="$t_ready" -v b="$t_reconnected" 'BEGIN { printf "%.1f", b - a }')
log "ready again ${downtime}s after the kill, all 3 robots reconnected ${reconnect}s later"
submit_batch "$HTTP" 5
log "submitted $ACCEPTED more tasks after the restart"
total=$(wc -l < "$SUBMITTED")
for _ in $(seq 1 120); do
  done_after=$(sql "SELECT count(*) FROM tasks WHERE type='Execute' AND status='RanToCompletion'")
  [[ $done_after -ge $(( total * 2 / 3 )) ]] && break
  sleep 0.5
done
log "after the restart: $done_after of $total completed"
[[ $done_after -gt $done_before ]] || fail "no task completed after the restart"
audit "$HTTP"
echo "FIGURES server_crash: submitted=$total completed_before_kill=$done_before running_at_kill=$running_before downtime_s=$downtime reconnect_s=$reconnect completed_at_end=$done_after statuses='$AUDIT_STATUS' lease_expiries=$(grep -c 'lease expired' "$WORK/server-a.log")"
finish 52351 18351 52361
echo "1 passed, 0 failed"
