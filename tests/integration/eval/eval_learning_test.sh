#!/usr/bin/env bash
# roomwise-eval-metrics learning against a real server (embedded PostgreSQL): with --predictor
# pooled the MAE is the predictor's (ListDoorPredictions), not the table's; after a restart with
# --predictor table it is the table's (ListOpenPossibilities), as before. Each time the expected
# numbers are recomputed here from the REST API and a truth CSV, and compared.
set -uo pipefail
BUILD=$1
SRC=$2
WORK=$(mktemp -d /tmp/roomwise-eval-learning.XXXXXX)
chmod 755 "$WORK"
GRPC=127.0.0.1:50273 HTTP=127.0.0.1:18273
PIDS=()
fail() { echo "FAIL: $*"; tail -20 "$WORK/server.log"; exit 1; }
source "$SRC/tests/lib/stop_pids.sh"
trap 'stop_pids; rm -rf "$WORK"' EXIT
api() { curl -sf "http://$HTTP$1"; }
start() {
  (cd "$SRC" && exec "$BUILD/server/app/roomwise-server" --data-dir "$WORK/data" \
     --embedded-pg-port 54397 --grpc-listen "$GRPC" --http-listen "$HTTP" --log-level warn "$@") \
    >> "$WORK/server.log" 2>&1 &
  PIDS+=($!)
  for _ in $(seq 1 300); do api /readyz >/dev/null && break; sleep 0.2; done
  api /readyz >/dev/null || fail "server not ready"
}
PY=${ROOMWISE_PYTHON3:-python3}
# A week of door 3 and door 8 every 10 minutes until an hour ago: door 3 open 09:00-12:00 UTC,
# door 8 open 13:00-17:00 (the measurements of the other doors are none). The truth: the same,
# 0.95 and 0.05.
"$PY" - "$WORK" <<'PYEOF'
import json, sys, time
work = sys.argv[1]
now = int(time.time())
readings = []
for door, (a, b) in ((3, (9, 12)), (8, (13, 17))):
    for t in range(now - 7 * 86400, now - 3600, 600):
        h = (t % 86400) // 3600
        readings.append({"id": f"{door}@{t}", "doorId": door, "measuredAt": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(t)), "open": a <= h < b})
json.dump({"source": "eval-learning-test", "readings": readings}, open(f"{work}/import.json", "w"))
with open(f"{work}/truth.csv", "w") as f:
    f.write("door_id,room_id,room_kind,weekday,hour,open_probability\n")
    for door in range(1, 17):
        for wd in range(1, 8):
            for h in range(24):
                p = 0.5
                if door == 3: p = 0.95 if 9 <= h < 12 else 0.05
                if door == 8: p = 0.95 if 13 <= h < 17 else 0.05
                f.write(f"{door},{door},office,{wd},{h},{p}\n")
PYEOF
# The MAE over working hours of working days from the REST API: the predictions of every
# weekday (predictor), or the table's rows.
expected() {
  for wd in 1 2 3 4 5 6 7; do api "/v1/door-predictions?weekday=$wd"; echo; done > "$WORK/pred.jsonl"
  api "/v1/open-possibilities" > "$WORK/table.json"
  "$PY" - "$WORK" "$1" <<'PYEOF'
import csv, json, sys
work, source = sys.argv[1], sys.argv[2]
truth = {(int(r["door_id"]), int(r["weekday"]), int(r["hour"])): float(r["open_probability"])
         for r in csv.DictReader(open(f"{work}/truth.csv"))}
p = {}
if source == "predictor":
    for line in open(f"{work}/pred.jsonl"):
        if not line.strip(): continue
        for d in json.loads(line)["doors"]:
            for h in d["hours"]:
                p[(d["doorId"], h["weekday"], h.get("hour", 0))] = h.get("pOpen", 0.0)
else:
    for r in json.load(open(f"{work}/table.json"))["possibilities"]:
        p[(r["doorId"], r["weekday"], int(r["startTime"][:2]))] = r.get("possibility", 0.0)
errs = [abs(p[k] - truth[k]) for k in truth if k[1] <= 5 and 8 <= k[2] < 18]
print(f"{sum(errs) / len(errs):.12f}")
PYEOF
}
measured() {
  "$BUILD/tools/roomwise-eval-metrics" learning --server "$GRPC" --truth "$WORK/truth.csv" --day 1 \
    > "$WORK/line.json" || fail "roomwise-eval-metrics learning"
  "$PY" -c 'import json,sys; print("%.12f" % json.load(open(sys.argv[1]))["mae_working_hours"])' "$WORK/line.json"
}

start --predictor pooled
curl -sf -X POST -H 'Content-Type: application/json' --data-binary "@$WORK/import.json" \
  "http://$HTTP/v1/measurements:import" > "$WORK/import.out" || fail "import"
grep -q '"stored":2' "$WORK/import.out" || fail "import stored too little: $(head -c 200 "$WORK/import.out")"
api "/v1/door-predictions?weekday=1&doorId=3" | grep -q '"model":"pooled"' || fail "the model is not pooled"
pooled=$(measured) want=$(expected predictor) table_then=$(expected table)
echo "pooled: MAE working hours $pooled (from ListDoorPredictions $want; the table's $table_then)"
[[ "$pooled" == "$want" ]] || fail "with --predictor pooled the MAE $pooled is not the predictor's $want"
[[ "$pooled" != "$table_then" ]] || fail "the predictor's MAE equals the table's ($pooled)"

stop_pids
PIDS=()
start --predictor table
table=$(measured) want=$(expected table)
echo "table: MAE working hours $table (from ListOpenPossibilities $want)"
[[ "$table" == "$want" ]] || fail "with --predictor table the MAE $table is not the table's $want"
[[ "$table" == "$table_then" ]] || fail "the table's MAE moved over a restart: $table_then -> $table"
echo "1 passed, 0 failed"
