#!/usr/bin/env bash
# roomwise-import against a real server (embedded PostgreSQL): the recorded tom door (FreMEn data,
# ../shared/data/doors/) imported as door 5, dated so that it lies in the past; a second import
# stores nothing twice; the learned possibilities moved; a restart keeps the idempotence.
set -uo pipefail
BUILD=$1
SRC=$2
TRACE=$SRC/../shared/data/doors/tom_door_2013_min.txt
WORK=$(mktemp -d /tmp/roomwise-import.XXXXXX)
chmod 755 "$WORK"
GRPC=127.0.0.1:50271 HTTP=127.0.0.1:18271
PIDS=()
fail() { echo "FAIL: $*"; tail -20 "$WORK/server.log"; exit 1; }
source "$SRC/tests/lib/stop_pids.sh"
trap 'stop_pids; rm -rf "$WORK"' EXIT
[[ -f $TRACE ]] || fail "no trace at $TRACE"
api() { curl -sf "http://$HTTP$1"; }
start() {
  (cd "$SRC" && exec "$BUILD/server/app/roomwise-server" --data-dir "$WORK/data" \
     --embedded-pg-port 54395 --grpc-listen "$GRPC" --http-listen "$HTTP" --log-level warn) \
    >> "$WORK/server.log" 2>&1 &
  PIDS+=($!)
  for _ in $(seq 1 300); do api /readyz >/dev/null && break; sleep 0.2; done
  api /readyz >/dev/null || fail "server not ready"
}
start
# Day 0 of the file is a Monday: the Monday four weeks before this one.
monday=$(date -u -d "last monday -28 days" +%s)
before=$(api "/v1/open-possibilities?doorId=5&weekday=1" | grep -o '"possibility":[0-9.]*' | cut -d: -f2 | sed -n 11p)
"$BUILD/tools/roomwise-import" --server "$GRPC" --file "$TRACE" --door 5 --offset-s "$monday" \
  --source tom-door > "$WORK/first.log" 2>&1 || { cat "$WORK/first.log"; fail "first import"; }
cat "$WORK/first.log"
grep -q "readings, stored 12960, duplicates 0, rejected 0" "$WORK/first.log" || fail "first import did not store 12960"
after=$(api "/v1/open-possibilities?doorId=5&weekday=1" | grep -o '"possibility":[0-9.]*' | cut -d: -f2 | sed -n 11p)
echo "door 5, Monday 10:00-11:00: possibility $before -> $after"
[[ "$before" != "$after" ]] || fail "the import did not change the learned possibility ($before)"
stop_pids
PIDS=()
start  # a restart: the (source, id) index keeps the import idempotent
"$BUILD/tools/roomwise-import" --server "$GRPC" --file "$TRACE" --door 5 --offset-s "$monday" \
  --source tom-door > "$WORK/second.log" 2>&1 || { cat "$WORK/second.log"; fail "second import"; }
tail -1 "$WORK/second.log"
grep -q "stored 0, duplicates 12960, rejected 0" "$WORK/second.log" || fail "the second import stored again"
"$BUILD/tools/roomwise-import" --server "$GRPC" --file "$TRACE" --bogus 1 > /dev/null 2>&1
[[ $? -eq 2 ]] || fail "an unknown flag is not exit 2"
echo "1 passed, 0 failed"
