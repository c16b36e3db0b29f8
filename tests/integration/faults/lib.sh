# Shared helpers of the fault tests (sourced, not run). Each test runs a real PostgreSQL cluster
# of its own (initdb in a temp dir, Unix socket only), real servers, simulator and agents on its
# own loopback ports, and removes all of it on exit. Every wait is bounded.
set -uo pipefail
BUILD=$1
SRC=$2
PG_BIN=${PG_BIN:-/usr/lib/postgresql/15/bin}
WORK=$(mktemp -d /tmp/roomwise-faults.XXXXXX)
chmod 755 "$WORK"
PIDS=()
PG_UP=0
SUBMITTED="$WORK/submitted.txt"
: > "$SUBMITTED"

log() { echo "[$(date +%T)] $*"; }
fail() {
  echo "FAIL: $*"
  for f in "$WORK"/server*.log; do [[ -f $f ]] && { echo "--- $f"; tail -20 "$f"; }; done
  exit 1
}

as_pg() { runuser -u postgres -- "$@"; }

# pg_start PORT: a throwaway cluster in $WORK/pg, socket in $WORK/pg (no TCP), fsync off.
pg_init() {
  PG_PORT=$1
  PG_DATA="$WORK/pg"
  mkdir -p "$PG_DATA" && chown postgres "$PG_DATA" && chmod 700 "$PG_DATA"
  as_pg "$PG_BIN/initdb" -D "$PG_DATA" -U postgres -A trust -E UTF8 --locale=C >"$WORK/initdb.log" 2>&1 \
    || { cat "$WORK/initdb.log"; fail "initdb"; }
  cat >> "$PG_DATA/postgresql.conf" <<CONF
listen_addresses = ''
unix_socket_directories = '$PG_DATA'
port = $PG_PORT
fsync = off
synchronous_commit = off
full_page_writes = off
max_connections = 100
CONF
  pg_up
  as_pg "$PG_BIN/createdb" -h "$PG_DATA" -p "$PG_PORT" -U postgres roomwise || fail "createdb"
  DB_URL="postgresql:///roomwise?host=$PG_DATA&port=$PG_PORT&user=postgres"
}
pg_up() {
  as_pg "$PG_BIN/pg_ctl" -D "$PG_DATA" -l "$PG_DATA/server.log" -w -t 30 start >/dev/null \
    || fail "pg_ctl start"
  PG_UP=1
}
pg_down() {
  as_pg "$PG_BIN/pg_ctl" -D "$PG_DATA" -m fast -w -t 30 stop >/dev/null || fail "pg_ctl stop"
  PG_UP=0
}
# sql QUERY: one value per line, fields separated by '|'.
sql() { "$PG_BIN/psql" -X -qAt -h "$PG_DATA" -p "$PG_PORT" -U postgres -d roomwise -c "$1"; }

# start_server NAME GRPC HTTP [extra flags]: runs in the background, PID in SERVER_PID_<NAME>.
start_server() {
  local name=$1 grpc=$2 http=$3
  shift 3
  (cd "$SRC" && exec "$BUILD/server/app/roomwise-server" --data-dir "$WORK/data-$name" \
     --database-url "$DB_URL" --grpc-listen "$grpc" --http-listen "$http" --speed "${SPEED:-20}" \
     "$@") >> "$WORK/server-$name.log" 2>&1 &
  PIDS+=($!)
  eval "SERVER_PID_$name=$!"
}
wait_ready() {  # wait_ready HTTP [seconds]
  local http=$1 tries=$(( ${2:-30} * 5 ))
  for _ in $(seq 1 "$tries"); do
    [[ $(curl -s -o /dev/null -w '%{http_code}' "http://$http/readyz") == 200 ]] && return 0
    sleep 0.2
  done
  return 1
}
start_sim() {  # start_sim GRPC_SERVER LISTEN [extra]
  local server=$1 listen=$2
  shift 2
  (cd "$SRC" && exec "$BUILD/simulator/roomwise-sim" --server "$server" --listen "$listen" \
     --schedule simulator/worlds/office/door_schedule.yaml --seed 7 "$@") >> "$WORK/sim.log" 2>&1 &
  PIDS+=($!)
}
start_agent() {  # start_agent GRPC_SERVER SIM ROBOT_ID [extra]; PID in LAST_PID
  local server=$1 sim=$2 id=$3
  shift 3
  (cd "$SRC" && exec "$BUILD/robot_agent/roomwise-agent" --server "$server" --sim "$sim" \
     --robot-id "$id" "$@") >> "$WORK/agent-$id.log" 2>&1 &
  PIDS+=($!)
  LAST_PID=$!
}

api() { curl -sf --max-time 5 "http://$1$2"; }
# submit HTTP X Y PRIORITY: one execute task through REST; its id goes to $SUBMITTED.
# Returns non-zero (and records nothing) when the server refused it.
submit() {
  local out id
  out=$(curl -s --max-time 5 -XPOST -H Content-Type:application/json "http://$1/v1/tasks" \
        -d "{\"target\":{\"x\":$2,\"y\":$3},\"priority\":$4,\"description\":\"faults\"}") || return 1
  id=$(echo "$out" | grep -o '"id":"[0-9]*"' | head -1 | grep -o '[0-9]*')
  [[ -n $id ]] || { echo "$out" >> "$WORK/submit-errors.log"; return 1; }
  echo "$id" >> "$SUBMITTED"
}
# Targets in rooms and corridors of the shipped office that the planner can reach.
TARGETS=("5 10" "15 10" "25 10" "35 10" "45 10" "9.4 4" "15.6 4" "21.9 12" "9.4 12" "28 4")
# submit_chain HTTP: a chain of three points (one assignment for one robot, run in order); its
# ids go to $SUBMITTED. Returns non-zero when the server refused it.
submit_chain() {
  local out ids
  out=$(curl -s --max-time 5 -XPOST -H Content-Type:application/json "http://$1/v1/tasks:chain" \
        -d '{"points":[{"x":9.4,"y":12},{"x":15.6,"y":12},{"x":21.9,"y":12}],"priority":3,"description":"faults chain"}') || return 1
  ids=$(echo "$out" | grep -o '"id":"[0-9]*"' | grep -o '[0-9]*')
  [[ $(echo "$ids" | grep -c .) -eq 3 ]] || { echo "$out" >> "$WORK/submit-errors.log"; return 1; }
  echo "$ids" >> "$SUBMITTED"
}
# submit_batch HTTP N: N tasks, the first of them a chain of three (counted as one), returns how
# many submissions were accepted in $ACCEPTED.
submit_batch() {
  local http=$1 n=$2 i t
  ACCEPTED=0
  submit_chain "$http" && ACCEPTED=$((ACCEPTED + 1))
  for ((i=1; i<n; i++)); do
    t=${TARGETS[$(( (RANDOM + i) % ${#TARGETS[@]} ))]}
    submit "$http" ${t% *} ${t#* } $(( 2 + i % 3 )) && ACCEPTED=$((ACCEPTED + 1))
  done
}

source "$SRC/tests/lib/audit.sh"

source "$SRC/tests/lib/stop_pids.sh"
cleanup() {
  stop_pids
  [[ $PG_UP -eq 1 ]] && as_pg "$PG_BIN/pg_ctl" -D "$PG_DATA" -m immediate -w -t 20 stop >/dev/null 2>&1
  [[ ${KEEP_WORK:-0} -eq 1 ]] && echo "work dir kept: $WORK" || rm -rf "$WORK"
}
trap cleanup EXIT

# finish PORTS...: cleanup, then no process naming one of our ports or our work dir is left.
finish() {
  local w=$WORK
  cleanup
  trap - EXIT
  local left=0 p
  for p in "$@"; do left=$(( left + $(pgrep -f "127.0.0.1:$p" | wc -l) )); done
  left=$(( left + $(pgrep -f "$w" | wc -l) ))
  [[ $left -eq 0 ]] || { echo "FAIL: $left processes left over"; exit 1; }
}

HEALTH_PROBE=${HEALTH_PROBE:-$BUILD/tests/integration/faults/roomwise_health_probe}
health() { "$HEALTH_PROBE" "$1" 2>&1; }  # health GRPC: SERVING / NOT_SERVING / ERROR ...
http_code() { curl -s -o "$WORK/body" -w '%{http_code}' --max-time 10 "http://$1$2"; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

