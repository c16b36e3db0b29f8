#!/usr/bin/env bash
# Fault: two servers on one database, the agents split between them and work submitted to
# both. The claim is one transaction with FOR UPDATE SKIP LOCKED, so no task may ever be
# Running for two robots: the tasks table is sampled throughout the run.
source "$(dirname "$0")/lib.sh"
GRPC_A=127.0.0.1:52353 HTTP_A=127.0.0.1:18353 GRPC_B=127.0.0.1:52354 HTTP_B=127.0.0.1:18354
SIM=127.0.0.1:52363
pg_init 52373
start_server a "$GRPC_A" "$HTTP_A"
start_server b "$GRPC_B" "$HTTP_B"
wait_ready "$HTTP_A" 60 || fail "server a not ready"
wait_ready "$HTTP_B" 60 || fail "server b not ready"
start_sim "$GRPC_A" "$SIM"
start_agent "$GRPC_A" "$SIM" twin-a --count 3
start_agent "$GRPC_B" "$SIM" twin-b --count 3
samples=0 violations=0 max_running=0
: > "$WORK/violations.txt"
sample() {
  local v r
  v=$(sample_invariants)
  samples=$((samples + 1))
  [[ -n $v ]] && { violations=$((violations + 1)); echo "$v" >> "$WORK/violations.txt"; }
  r=$(sql "SELECT count(*) FROM tasks WHERE status='Running'")
  [[ $r -gt $max_running ]] && max_running=$r
}
# Work to both servers in rounds, sampling the table between the submissions.
for round in 1 2 3; do
  submit_batch "$HTTP_A" 5; sa=$ACCEPTED
  sample
  submit_batch "$HTTP_B" 5; sb=$ACCEPTED
  log "round $round: $sa tasks to server a, $sb to server b"
  for _ in $(seq 1 10); do sample; sleep 0.3; done
done
total=$(wc -l < "$SUBMITTED")
for _ in $(seq 1 40); do
  sample
  done_n=$(sql "SELECT count(*) FROM tasks WHERE type='Execute' AND status='RanToCompletion'")
  [[ $done_n -ge $(( total * 2 / 3 )) ]] && break
  sleep 0.3
done
[[ $violations -eq 0 ]] || fail "$violations of $samples samples broke an invariant: $(sort -u "$WORK/violations.txt" | head -5)"
bad=$(check_tokens)
[[ -z $bad ]] || fail "$bad"
by_a=$(grep -c "robot twin-a-[0-9] <- " "$WORK/server-a.log")
by_b=$(grep -c "robot twin-b-[0-9] <- " "$WORK/server-b.log")
[[ $by_a -gt 0 && $by_b -gt 0 ]] || fail "both servers must hand out work (a: $by_a, b: $by_b)"
exec_a=$(sql "SELECT count(*) FROM tasks WHERE type='Execute' AND robot_id LIKE 'twin-a-%'")
exec_b=$(sql "SELECT count(*) FROM tasks WHERE type='Execute' AND robot_id LIKE 'twin-b-%'")
audit "$HTTP_A"
audit "$HTTP_B"
echo "FIGURES two_servers: submitted=$total completed=$done_n samples=$samples violations=$violations max_running=$max_running handouts_a=$by_a handouts_b=$by_b execute_by_robots_of_a=$exec_a execute_by_robots_of_b=$exec_b grants=$(wc -l < "$WORK/grants.txt") lost_races=$(cat "$WORK"/server-*.log | grep -ci 'abort\|lost race') statuses='$AUDIT_STATUS'"
finish 52353 18353 52354 18354 52363
echo "1 passed, 0 failed"
