# The end-state audit of the end-to-end and fault tests (sourced, not run). An audit never skips:
# every check either holds or fails the test (an audit that skips is a test that cannot fail).
#
# The caller defines:
#   sql QUERY      one value per line, fields separated by '|', against the server's database
#   fail MESSAGE   print and exit non-zero
#   log MESSAGE    print with a time stamp
#   SUBMITTED      a file with one id per line: every execute task the test (or its simulator)
#                  submitted, chains included
#   WORK           the test's work directory
#   AGENT_LOGS     (check_tokens) a glob of the agents' logs; default "$WORK"/agent-*.log

audit_api() { curl -sf --max-time 5 "http://$1$2"; }

# sample_invariants: the tasks table never has one robot on two assignments (two attempt
# tokens Running at once: a chain is one assignment with one token), one door gathered twice,
# one station reserved by two tasks, or one attempt token on two robots. Prints violations;
# empty output is good.
sample_invariants() {
  sql "SELECT 'robot '||robot_id||' runs '||count(DISTINCT attempt_token)||' assignments (tokens '
              ||string_agg(DISTINCT attempt_token::text, ',')||')'
         FROM tasks WHERE status='Running' GROUP BY robot_id HAVING count(DISTINCT attempt_token) > 1
       UNION ALL
       SELECT 'door '||door_id||' gathered by '||count(*)||' tasks' FROM tasks
         WHERE status='Running' AND type='GatherEnvironmentInfo' GROUP BY door_id HAVING count(*) > 1
       UNION ALL
       SELECT 'station '||station_id||' held by '||count(*)||' tasks' FROM tasks
         WHERE status='Running' AND type='Charging' GROUP BY station_id HAVING count(*) > 1
       UNION ALL
       SELECT 'attempt token '||attempt_token||' on tasks of two robots' FROM tasks
         WHERE status='Running' GROUP BY attempt_token HAVING count(DISTINCT robot_id) > 1
       UNION ALL
       SELECT 'task '||id||' is Running without a robot' FROM tasks
         WHERE status='Running' AND robot_id IS NULL" 2>&1
}

# audit HTTP: the end state, strictly.
# - every submitted task exists, is listed by GET /v1/tasks and has a valid status, and no
#   execute task exists that was not submitted (a duplicate);
# - no invariant of sample_invariants is broken;
# - every Running task is held by a robot the API reports as connected;
# - chains ran in order: a finished task's prerequisite finished, and no later;
# - a task that a robot's result ended carries no lease (Running rows only hold one).
# Sets AUDIT_SUBMITTED, AUDIT_DONE and AUDIT_STATUS.
audit() {
  local http=$1 ids n_sub n_found bad v robots r dup missing order
  n_sub=$(sort -u "$SUBMITTED" | wc -l)
  [[ $n_sub -gt 0 ]] || fail "audit: no task was submitted"
  ids=$(sort -u "$SUBMITTED" | paste -sd,)
  n_found=$(sql "SELECT count(*) FROM tasks WHERE id IN ($ids)")
  [[ $n_found -eq $n_sub ]] || fail "audit: $n_sub tasks submitted, $n_found found in the tasks table"
  # The API agrees with the table: every submitted id is listed (walking every page).
  : > "$WORK/listed.txt"
  local token="" page
  for _ in $(seq 1 1000); do
    page=$(audit_api "$http" "/v1/tasks?type=TASK_TYPE_EXECUTE&pageSize=1000${token:+&pageToken=$token}") \
      || fail "audit: GET /v1/tasks failed"
    echo "$page" | grep -o '"id":"[0-9]*"' | grep -o '[0-9]*' >> "$WORK/listed.txt"
    token=$(echo "$page" | grep -o '"nextPageToken":"[^"]*"' | cut -d'"' -f4)
    [[ -n $token ]] || break
  done
  sort -o "$WORK/listed.txt" "$WORK/listed.txt"
  missing=$(sort -u "$SUBMITTED" | comm -23 - "$WORK/listed.txt" | head -5 | paste -sd' ')
  [[ -z $missing ]] || fail "audit: submitted tasks not listed by GET /v1/tasks: $missing"
  bad=$(sql "SELECT id||' '||status FROM tasks WHERE id IN ($ids) AND status NOT IN
              ('Pending','Running','RanToCompletion','Canceled','Error')")
  [[ -z $bad ]] || fail "audit: invalid status: $bad"
  dup=$(sql "SELECT count(*) FROM tasks WHERE type='Execute' AND id NOT IN ($ids)")
  [[ $dup -eq 0 ]] || fail "audit: $dup execute tasks exist that the test did not submit (duplicates)"
  v=$(sample_invariants)
  [[ -z $v ]] || fail "audit: $v"
  robots=$(audit_api "$http" /v1/robots | sed 's/},{"id"/}\n{"id"/g')
  for r in $(sql "SELECT DISTINCT robot_id FROM tasks WHERE status='Running'"); do
    echo "$robots" | grep "\"id\":\"$r\"" | grep -q '"connected":true' \
      || fail "audit: a Running task is held by $r, which is not connected: $(sql "SELECT string_agg(id::text, ',') FROM tasks WHERE status='Running' AND robot_id='$r'")"
  done
  order=$(sql "SELECT 'task '||t.id||' finished but its prerequisite '||d.id||' is '||d.status
                 ||CASE WHEN d.status='RanToCompletion' THEN ' (finished later)' ELSE '' END
               FROM tasks t JOIN tasks d ON d.id = t.dependency
               WHERE t.status='RanToCompletion'
                 AND (d.status <> 'RanToCompletion' OR d.finish_time > t.finish_time)")
  [[ -z $order ]] || fail "audit: chain order broken: $order"
  bad=$(sql "SELECT id||' '||status FROM tasks WHERE status <> 'Running' AND lease_expires_at IS NOT NULL")
  [[ -z $bad ]] || fail "audit: tasks that are not Running still hold a lease: $bad"
  AUDIT_SUBMITTED=$n_sub
  AUDIT_DONE=$(sql "SELECT count(*) FROM tasks WHERE id IN ($ids) AND status='RanToCompletion'")
  AUDIT_STATUS=$(sql "SELECT string_agg(status||'='||n, ' ' ORDER BY status) FROM
                       (SELECT status, count(*) n FROM tasks WHERE id IN ($ids) GROUP BY status) s")
  log "AUDIT ok: submitted $n_sub, found $n_found, $AUDIT_STATUS"
}

# check_tokens: every attempt token the agents received went to exactly one robot, and a task
# was handed out at most attempts + 1 times (each new hand-out follows a requeue, which counts
# an attempt). Reads the agents' logs; prints violations.
check_tokens() {
  # shellcheck disable=SC2086
  cat ${AGENT_LOGS:-"$WORK"/agent-*.log} \
    | sed -n 's/.*\] \([^ ]*\): task \[\([0-9, ]*\)\] received: .* token \([0-9]*\) .*/\1 \2 \3/p' \
    | tr ',' ' ' > "$WORK/grants.txt"
  [[ -s "$WORK/grants.txt" ]] || { echo "no task grant found in the agents' logs"; return; }
  awk '{ print $NF, $1 }' "$WORK/grants.txt" | sort -u \
    | awk '{ n[$1]++ } END { for (t in n) if (n[t] > 1) print "attempt token " t " was given to " n[t] " robots" }'
  awk '{ for (i = 2; i < NF; i++) print $i }' "$WORK/grants.txt" | sort -n | uniq -c \
    | while read -r n id; do
        [[ $n -le 1 ]] && continue
        a=$(sql "SELECT attempts FROM tasks WHERE id = $id")
        [[ $n -le $(( a + 1 )) ]] || echo "task $id handed out $n times with attempts $a"
      done
}

# use_embedded_db DATA_DIR PORT: sql() reads the server's embedded cluster through its socket
# (roomwise-server --data-dir DATA_DIR --embedded-pg-port PORT).
use_embedded_db() {
  AUDIT_PG_SOCKET="$1/pgdata" AUDIT_PG_PORT=$2
  sql() {
    "${PG_BIN:-/usr/lib/postgresql/15/bin}/psql" -X -qAt -h "$AUDIT_PG_SOCKET" -p "$AUDIT_PG_PORT" \
      -U roomwise -d roomwise -c "$1"
  }
}

# stop_sim_and_collect PID SIM_LOG: stops the simulator (so no submission is in flight between
# its log and the table) and appends the ids of every task its workload submitted to $SUBMITTED.
stop_sim_and_collect() {
  local pid=$1 simlog=$2
  kill -TERM "$pid" 2>/dev/null
  for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$pid" 2>/dev/null && fail "the simulator did not stop"
  sed -n 's/.*workload: submitted task(s) \[\([0-9 ]*\)\].*/\1/p' "$simlog" | tr ' ' '\n' \
    | grep . >> "$SUBMITTED"
}
