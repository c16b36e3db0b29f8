#!/usr/bin/env bash
# Fault: an agent is killed with SIGKILL while it holds a task. After the lease (here 30
# simulated s = 6 wall s at 5x; the server keeps leases at least 5 wall s) the server releases
# it: a gather task ends in Error and frees its door; an execute task goes back to Pending with
# attempts + 1 and another robot takes it.
source "$(dirname "$0")/lib.sh"
GRPC=127.0.0.1:52355 HTTP=127.0.0.1:18355 SIM=127.0.0.1:52365
LEASE_S=30
SPEED=${SPEED:-5}
pg_init 52375
start_server a "$GRPC" "$HTTP" --lease-seconds $LEASE_S
wait_ready "$HTTP" 60 || fail "server not ready"
start_sim "$GRPC" "$SIM"

# 1. Gather: with no execute work queued a robot is sent to measure a door.
start_agent "$GRPC" "$SIM" lease-g --start-x 25 --start-y 10
VICTIM=$LAST_PID
row=""
for _ in $(seq 1 150); do
  row=$(sql "SELECT t.id||'|'||t.door_id FROM tasks t JOIN doors d ON d.id = t.door_id
             WHERE t.status='Running' AND t.type='GatherEnvironmentInfo' AND t.robot_id='lease-g'
               AND d.is_used")
  [[ -n $row ]] && break
  sleep 0.1
done
[[ -n $row ]] || fail "lease-g never held a gather task"
kill -KILL "$VICTIM"; wait "$VICTIM" 2>/dev/null
t_kill=$(date +%s.%N)
gid=${row%|*} door=${row#*|}
log "killed lease-g holding gather task $gid (door $door)"
for _ in $(seq 1 200); do
  st=$(sql "SELECT status FROM tasks WHERE id = $gid")
  [[ $st != Running ]] && break
  sleep 0.1
done
t_gather=$(elapsed "$t_kill" "$(date +%s.%N)")
[[ $st == Error ]] || fail "gather task $gid is $st after the lease, expected Error"
err=$(sql "SELECT last_error FROM tasks WHERE id = $gid")
used=$(sql "SELECT is_used FROM doors WHERE id = $door")
[[ $err == *"lease expired"* ]] || fail "gather task $gid: last_error '$err'"
[[ $used == f ]] || fail "door $door still in use after its gather task's lease expired"
log "gather task $gid: $st ('$err') ${t_gather}s after the kill; door $door free"

# 2. Execute: far targets for a robot at the other end of the corridor, so it is on its way
# when killed.
for _ in 1 2 3; do submit "$HTTP" 45 10 4 || fail "submission"; done
start_agent "$GRPC" "$SIM" lease-x --start-x 3 --start-y 10
VICTIM=$LAST_PID
row=""
for _ in $(seq 1 150); do
  row=$(sql "SELECT id||'|'||attempts FROM tasks WHERE status='Running' AND type='Execute'
             AND robot_id='lease-x' ORDER BY id LIMIT 1")
  [[ -n $row ]] && break
  sleep 0.1
done
[[ -n $row ]] || fail "lease-x never held an execute task"
kill -KILL "$VICTIM"; wait "$VICTIM" 2>/dev/null
t_kill=$(date +%s.%N)
xid=${row%|*} att=${row#*|}
log "killed lease-x holding execute task $xid (attempts $att)"
for _ in $(seq 1 200); do
  st=$(sql "SELECT status||'|'||attempts||'|'||coalesce(last_error,'') FROM tasks WHERE id = $xid")
  [[ ${st%%|*} != Running ]] && break
  sleep 0.1
done
t_exec=$(elapsed "$t_kill" "$(date +%s.%N)")
IFS='|' read -r xst xatt xerr <<< "$st"
[[ $xst == Pending && $xatt -eq $((att + 1)) && $xerr == *"lease expired"* ]] \
  || fail "execute task $xid after the lease: $st (expected Pending, attempts $((att + 1)), lease expired)"
conn=$(api "$HTTP" /v1/robots | sed 's/},{"id"/}\n{"id"/g' | grep '"id":"lease-x"')
echo "$conn" | grep -q '"connected":true' && fail "lease-x still reported connected: $conn"
log "execute task $xid: Pending, attempts $xatt ('$xerr') ${t_exec}s after the kill"

# 3. Another robot finishes it (after the retry back-off of 30 simulated s x 2^attempts).
start_agent "$GRPC" "$SIM" lease-h --start-x 40 --start-y 10
for _ in $(seq 1 150); do
  fin=$(sql "SELECT status||'|'||coalesce(robot_id,'') FROM tasks WHERE id = $xid")
  [[ $fin == RanToCompletion* ]] && break
  sleep 0.2
done
[[ $fin == "RanToCompletion|lease-h" ]] || fail "execute task $xid was not finished by lease-h: $fin"
log "execute task $xid finished by lease-h"
audit "$HTTP"
echo "FIGURES lease_expiry: lease_s=$LEASE_S(sim) speed=$SPEED gather_released_after_s=$t_gather execute_requeued_after_s=$t_exec attempts=$att->$xatt finished_by=lease-h statuses='$AUDIT_STATUS'"
finish 52355 18355 52365
echo "1 passed, 0 failed"
