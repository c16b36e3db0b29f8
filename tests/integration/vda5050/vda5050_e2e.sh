#!/usr/bin/env bash
# End-to-end over VDA 5050 2.1.0: mosquitto, a real server (embedded PostgreSQL), the simulator
# (doors fixed: offices open, other rooms closed), the roomwise-vda5050 bridge and three
# roomwise-vda5050-vehicle processes, in real time (--speed 1). Checks that hostile messages
# are rejected and counted, execute tasks into offices complete, a task into a meeting room fails
# at its closed door ("door closed") with a measurement of that door, a vehicle killed with
# SIGKILL is reported CONNECTIONBROKEN by the broker's last will, marked disconnected and its
# task requeued, and that every captured MQTT message validates against the official schemas
# (and the QoS/retained rules); also door contact sensor readings, a server-side cancel
# (cancelOrder), and that each vehicle's factsheet is shown on GET /v1/robots (the fourth
# vehicle's only after the bridge asked for it with factsheetRequest). Every wait is bounded; all processes are stopped at the end.
set -uo pipefail
BUILD=$1
SRC=$2
WORK=$(mktemp -d /tmp/roomwise-vda5050-e2e.XXXXXX)
chmod 755 "$WORK"
GRPC=127.0.0.1:57101 HTTP=127.0.0.1:57102 SIM=127.0.0.1:57103 MQTT_PORT=57104 PG_PORT=57105
METRICS=127.0.0.1:57106
PIDS=()
fail() {
  echo "FAIL: $*"
  for f in server bridge vda-1 vda-2 vda-3; do echo "--- $f.log"; tail -25 "$WORK/$f.log" 2>/dev/null; done
  exit 1
}
source "$SRC/tests/lib/stop_pids.sh"
cleanup() {
  stop_pids
  # VDA5050_E2E_KEEP=<dir>: keep the logs and the capture there.
  if [[ -n "${VDA5050_E2E_KEEP:-}" ]]; then mkdir -p "$VDA5050_E2E_KEEP" && cp "$WORK"/*.log "$WORK"/*.txt "$VDA5050_E2E_KEEP"/ 2>/dev/null; fi
  rm -rf "$WORK"
}
trap cleanup EXIT
api() { curl -sf "http://$HTTP$1"; }
# wait_for <seconds> <command...>: poll every 0.5 s until the command succeeds.
wait_for() {
  local deadline=$((SECONDS + $1)); shift
  until "$@"; do [[ $SECONDS -lt $deadline ]] || return 1; sleep 0.5; done
}
submit() {
  curl -sf -XPOST -H Content-Type:application/json "http://$HTTP/v1/tasks" \
    -d "{\"target\":{\"x\":$1,\"y\":$2},\"priority\":${3:-3}}" | grep -o '"id":"[0-9]*"' | head -1 | grep -o '[0-9]*'
}
task_field() { api "/v1/tasks/$1" | grep -o "\"$2\":[^,}]*" | head -1 | cut -d: -f2- | tr -d '"'; }

cd "$SRC"
cat > "$WORK/door_sensors.yaml" <<MAP
sensors:
  - {topic: zigbee2mqtt/kitchen_door, door_id: 5, field: contact, open_when: false}
MAP
cat > "$WORK/mosquitto.conf" <<CONF
listener $MQTT_PORT 127.0.0.1
allow_anonymous true
persistence false
CONF
mosquitto -c "$WORK/mosquitto.conf" > "$WORK/mosquitto.log" 2>&1 &
PIDS+=($!)
wait_for 10 mosquitto_pub -h 127.0.0.1 -p $MQTT_PORT -t roomwise/ping -m up 2>/dev/null || fail "mosquitto not up"

"$BUILD/server/app/roomwise-server" --data-dir "$WORK/data" --embedded-pg-port $PG_PORT \
  --grpc-listen "$GRPC" --http-listen "$HTTP" --speed 1 --lease-seconds 15 > "$WORK/server.log" 2>&1 &
PIDS+=($!)
wait_for 60 api /readyz >/dev/null || fail "server not ready"

"$BUILD/simulator/roomwise-sim" --server "$GRPC" --listen "$SIM" \
  --schedule tests/data/vda5050_door_schedule.yaml --workload-rate 0 --seed 7 > "$WORK/sim.log" 2>&1 &
PIDS+=($!)

"$BUILD/vda5050_bridge/roomwise-vda5050" --server "$GRPC" --broker-port $MQTT_PORT \
  --manufacturer roomwise --serial-numbers vda-1,vda-2,vda-3,vda-4 --release-nodes 4 \
  --metrics-listen "$METRICS" --door-sensor-map "$WORK/door_sensors.yaml" > "$WORK/bridge.log" 2>&1 &
PIDS+=($!)
wait_for 20 curl -sf "http://$METRICS/metrics" -o /dev/null || fail "bridge /metrics not up"

# Hostile and malformed messages on a bridged vehicle's state topic, before the capture starts:
# rejected with a logged reason, counted, and the bridge carries on.
ST=uagv/v2/roomwise/vda-1/state
pub() { mosquitto_pub -h 127.0.0.1 -p $MQTT_PORT -t "$ST" "$@"; }
pub -m 'not json {'
pub -m '{"headerId":1}'
{ head -c 300000 /dev/zero | tr '\0' '['; head -c 300000 /dev/zero | tr '\0' ']'; } > "$WORK/deep.json"
pub -f "$WORK/deep.json"
pub -m '{"headerId":1,"timestamp":"2026-12-18T00:00:00Z","version":"2.1.0","manufacturer":"roomwise","serialNumber":"vda-2","orderId":"","orderUpdateId":0,"lastNodeId":"","lastNodeSequenceId":0,"nodeStates":[],"edgeStates":[],"driving":false,"actionStates":[],"batteryState":{"batteryCharge":50,"charging":false},"operatingMode":"AUTOMATIC","errors":[],"safetyState":{"eStop":"NONE","fieldViolation":false}}'
printf '\xff\xfe\x00\x01' > "$WORK/binary"
pub -f "$WORK/binary"
rejected_by() { curl -sf "http://$METRICS/metrics" | grep "roomwise_vda5050_messages_rejected_total{topic=\"state\",reason=\"$1\"}"; }
for reason in not_json schema too_deep wrong_vehicle; do
  wait_for 10 rejected_by $reason >/dev/null || fail "no rejection counted for $reason: $(curl -sf http://$METRICS/metrics)"
done
# Factsheets (retained topic, so published here without the flag): one that breaks the schema
# and one that passes it but names a series longer than the server keeps.
FS='{"headerId":1,"timestamp":"2026-12-18T00:00:00Z","version":"2.1.0","manufacturer":"roomwise","serialNumber":"vda-1","typeSpecification":{"seriesName":"SERIES","agvKinematic":"DIFF","agvClass":"CARRIER","maxLoadMass":1,"localizationTypes":["NATURAL"],"navigationTypes":["AUTONOMOUS"]},"physicalParameters":{"speedMin":0,"speedMax":1,"accelerationMax":1,"decelerationMax":1,"heightMax":1,"width":1,"length":1},"protocolLimits":{"maxStringLens":{},"maxArrayLens":{},"timing":{"minOrderInterval":1,"minStateInterval":1}},"protocolFeatures":{"optionalParameters":[],"agvActions":[]},"agvGeometry":{},"loadSpecification":{}}'
FST=uagv/v2/roomwise/vda-1/factsheet
mosquitto_pub -h 127.0.0.1 -p $MQTT_PORT -t "$FST" -m "${FS/DIFF/HOVER}"
mosquitto_pub -h 127.0.0.1 -p $MQTT_PORT -t "$FST" -m "${FS/SERIES/$(head -c 300 /dev/zero | tr '\0' x)}"
factsheet_rejected() { curl -sf "http://$METRICS/metrics" | grep "roomwise_vda5050_messages_rejected_total{topic=\"factsheet\",reason=\"$1\"}"; }
for reason in schema unusable; do
  wait_for 10 factsheet_rejected $reason >/dev/null || fail "no factsheet rejection counted for $reason: $(curl -sf http://$METRICS/metrics)"
done
kill -0 "${PIDS[-1]}" || fail "the bridge died on hostile input"
echo "hostile messages rejected: $(curl -sf "http://$METRICS/metrics" | grep -c 'rejected_total{topic="state"') reasons"

# A building door contact sensor (Zigbee2MQTT style): open, the same again (a repeat, dropped),
# closed, and a malformed reading (rejected): two measurements of door 5 from the sensor source
# door-sensors (ReportDoorStates, not a robot).
zpub() { mosquitto_pub -h 127.0.0.1 -p $MQTT_PORT -t zigbee2mqtt/kitchen_door -m "$1"; }
zpub '{"contact":false,"battery":97,"linkquality":120}'
zpub '{"contact":false,"battery":97,"linkquality":118}'
sleep 0.3
zpub '{"contact":true,"battery":97,"linkquality":118}'
zpub '{"contact":"maybe"}'
sensor_count() { api "/v1/measurements?doorId=5&pageSize=1000" | grep -o '"source":"sensor:door-sensors"' | wc -l; }
sensor_measured() { [[ $(sensor_count) -ge 2 ]]; }
wait_for 20 sensor_measured || fail "door sensor readings not stored: $(api '/v1/measurements?doorId=5')"
[[ $(sensor_count) -eq 2 ]] || fail "door sensor repeat not de-duplicated: $(api '/v1/measurements?doorId=5')"
metrics=$(curl -sf "http://$METRICS/metrics")
echo "$metrics" | grep -q 'door_sensor_readings_total{outcome="repeated"} 1' || fail "no repeat counted: $metrics"
echo "$metrics" | grep -q 'door_sensor_readings_total{outcome="rejected",reason="schema"} 1' || fail "no rejection counted: $metrics"
echo "door sensor: 2 measurements of door 5 stored, 1 repeat dropped, 1 malformed reading rejected"

# Capture everything on the VDA 5050 topics from here on.
mosquitto_sub -h 127.0.0.1 -p $MQTT_PORT -q 1 -t 'uagv/#' -F '%t %q %r %p' > "$WORK/capture.txt" 2>"$WORK/capture.err" &
PIDS+=($!)
sleep 0.5

declare -A VEHICLE_PID
vehicle() {  # vehicle SERIAL X [BATTERY % [FLAGS...]]
  "$BUILD/vda5050_bridge/roomwise-vda5050-vehicle" --broker-port $MQTT_PORT --sim "$SIM" \
    --manufacturer roomwise --serial-number "$1" --start-x "$2" --start-y 10 --drive-speed-mps 1.5 \
    --battery "${3:-100}" --broker-keep-alive-s 2 "${@:4}" >> "$WORK/$1.log" 2>&1 &
  PIDS+=($!)
  VEHICLE_PID[$1]=$!
}
vehicle vda-1 5
vehicle vda-2 20
vehicle vda-3 35
connected() { [[ $(api /v1/robots | grep -o '"connected":true' | wc -l) -ge 3 ]]; }
wait_for 30 connected || fail "the three vehicles did not connect: $(api /v1/robots)"
echo "robots: $(api /v1/robots | grep -o '"id":"vda-[0-9]"' | tr '\n' ' ')"
! api /v1/robots | grep -q '"id":"door-sensors"' || fail "the door sensors appear as a robot: $(api /v1/robots)"

# Each vehicle's factsheet on its robot: what the vehicle published (its serial number, DIFF,
# its --drive-speed-mps as speedMax), through the bridge's Hello or factsheet update.
factsheets_shown() {  # factsheets_shown SERIAL...
  api /v1/robots | python3 -c '
import json, sys
robots = {r["id"]: r for r in json.load(sys.stdin)["robots"]}
for serial in sys.argv[1:]:
    f = robots.get(serial, {}).get("factsheet")
    if not f:
        sys.exit(1)
    assert (f["protocol"], f["protocolVersion"], f["manufacturer"], f["serialNumber"]) == \
        ("VDA 5050", "2.1.0", "roomwise", serial), f
    assert (f["seriesName"], f["agvKinematic"], f["agvClass"]) == ("roomwise-sim", "DIFF", "CARRIER"), f
    assert abs(f["maxSpeedMps"] - 1.5) < 1e-9 and "roomwise.senseDoor" in f["supportedActions"], f
    assert f["receivedAt"] and f["localizationTypes"] == ["NATURAL"], f
' "$@"
}
wait_for 20 factsheets_shown vda-1 vda-2 vda-3 || fail "factsheets not shown: $(api /v1/robots)"
echo "factsheets on GET /v1/robots: vda-1 vda-2 vda-3 (roomwise-sim, DIFF, 1.5 m/s)"

# Execute tasks into offices (doors open) and one into a meeting room (door 3 closed).
t1=$(submit 3.2 4.0) t2=$(submit 21.9 4.0) t3=$(submit 40.6 16.0)
closed=$(submit 15.6 4.0 4)
[[ -n "$t1" && -n "$t2" && -n "$t3" && -n "$closed" ]] || fail "task submission"
completed() {
  local n=0 id
  for id in $t1 $t2 $t3; do task_field "$id" status | grep -q RAN_TO_COMPLETION && n=$((n + 1)); done
  [[ $n -ge 3 ]]
}
wait_for 120 completed || fail "execute tasks not completed: $(for id in $t1 $t2 $t3; do api /v1/tasks/$id; echo; done)"
echo "execute tasks $t1 $t2 $t3 completed"

door_failed() { task_field "$closed" lastError | grep -q "door closed"; }
wait_for 90 door_failed || fail "task $closed into the closed meeting room: $(api /v1/tasks/$closed)"
echo "task $closed: attempts $(task_field "$closed" attempts), last error '$(task_field "$closed" lastError)'"
door3_closed() { api "/v1/measurements?doorId=3&pageSize=1000" | grep -q '"robotId":"vda-'; }
wait_for 20 door3_closed || fail "no measurement of door 3 by a vehicle: $(api '/v1/measurements?doorId=3')"
m3=$(api "/v1/measurements?doorId=3&pageSize=1000")
echo "$m3" | grep -q '"open":true' && fail "door 3 is always closed, yet measured open: $m3"
echo "measurements: $(api '/v1/measurements?pageSize=1000' | grep -o '"robotId":"vda-[0-9]"' | wc -l) by vehicles, door 3 measured closed"
grep -q "order roomwise-[0-9]* update [1-9]" "$WORK/bridge.log" || fail "no order update released more nodes"

# A vehicle that drops off: a far task, then SIGKILL the vehicle that holds it.
far=$(submit 46.8 4.0 4)
held_by() { task_field "$far" robotId | grep -q 'vda-'; }
wait_for 60 held_by || fail "task $far was not handed out: $(api /v1/tasks/$far)"
victim=$(task_field "$far" robotId)
kill -KILL "${VEHICLE_PID[$victim]}"
wait "${VEHICLE_PID[$victim]}" 2>/dev/null
echo "killed $victim while it held task $far"
broken() { grep -q "vehicle $victim is CONNECTIONBROKEN" "$WORK/bridge.log"; }
wait_for 20 broken || fail "no CONNECTIONBROKEN (last will) for $victim"
disconnected() {
  api /v1/robots | sed 's/},{"id"/}\n{"id"/g' | grep "\"id\":\"$victim\"" | grep -vq '"connected":true'
}
wait_for 20 disconnected || fail "$victim still connected: $(api /v1/robots)"
requeued() { [[ "$(task_field "$far" robotId)" != "$victim" ]] || ! task_field "$far" status | grep -q RUNNING; }
wait_for 60 requeued || fail "task $far still held by $victim: $(api /v1/tasks/$far)"
echo "$victim disconnected; task $far requeued: $(task_field "$far" status) $(task_field "$far" robotId)"

# The server cancels a running task: the bridge sends instantActions cancelOrder.
cancel_me=$(submit 3.2 16.0 4)
running() { task_field "$cancel_me" status | grep -q RUNNING; }
wait_for 60 running || fail "task $cancel_me never ran: $(api /v1/tasks/$cancel_me)"
holder=$(task_field "$cancel_me" robotId)
curl -sf -XPOST -H Content-Type:application/json "http://$HTTP/v1/tasks/$cancel_me:cancel" -d '{"reason":"e2e"}' \
  >/dev/null || fail "cancel of task $cancel_me"
canceled() { grep -q "$holder: task \[$cancel_me\] canceled by the server" "$WORK/bridge.log" \
             && grep -q "instant action cancelOrder" "$WORK/$holder.log"; }
wait_for 20 canceled || fail "no cancelOrder for task $cancel_me on $holder"
echo "task $cancel_me canceled on $holder: $(task_field "$cancel_me" status)"

# A chain over VDA 5050: three points in three offices as one assignment, so one order whose
# goal nodes are the three tasks, run in order by one vehicle.
chain=$(curl -sf -XPOST -H Content-Type:application/json "http://$HTTP/v1/tasks:chain" \
  -d '{"points":[{"x":3.2,"y":4.0},{"x":9.4,"y":4.0},{"x":21.9,"y":4.0}],"priority":4}' \
  | grep -o '"id":"[0-9]*"' | grep -o '[0-9]*' | tr '\n' ' ')
[[ $(echo $chain | wc -w) -eq 3 ]] || fail "chain submission: '$chain'"
chain_done() {
  local id
  for id in $chain; do task_field "$id" status | grep -q RAN_TO_COMPLETION || return 1; done
}
wait_for 120 chain_done || fail "chain $chain not completed: $(for id in $chain; do api /v1/tasks/$id; echo; done)"
chain_robots=$(for id in $chain; do task_field "$id" robotId; done | sort -u)
[[ $(echo "$chain_robots" | wc -l) -eq 1 ]] || fail "the chain's tasks ran on several vehicles: $chain_robots"
read -r c1 c2 c3 <<< "$chain"
grep -q "task \[$c1,$c2,$c3\] (execute, token [0-9]*) -> order" "$WORK/bridge.log" \
  || fail "no single order for the chain's tasks $c1 $c2 $c3: $(grep -- '-> order' "$WORK/bridge.log" | tail -5)"
echo "chain $chain completed by $chain_robots in one order"

# Charging over VDA 5050: a fourth vehicle joins with 8 % battery (below the charging
# threshold), gets a charging task at a station, charges (startCharging) to the target and the
# bridge ends it with stopCharging; the task completes.
# It publishes its factsheet only when asked, so the bridge must send factsheetRequest.
vehicle vda-4 45 8 --factsheet-on-connect false
charging_task() { api "/v1/tasks?robotId=vda-4&type=TASK_TYPE_CHARGING" | grep -o '"id":"[0-9]*"' | head -1 | grep -o '[0-9]*'; }
charged() { local id; id=$(charging_task); [[ -n $id ]] && task_field "$id" status | grep -q RAN_TO_COMPLETION; }
wait_for 150 charged || fail "vda-4 did not complete a charging task: $(api '/v1/tasks?robotId=vda-4'); $(tail -5 "$WORK/vda-4.log")"
grep -q "instant action stopCharging" "$WORK/vda-4.log" \
  || fail "no stopCharging after the charge: $(tail -5 "$WORK/vda-4.log")"
wait_for 20 factsheets_shown vda-4 || fail "vda-4's factsheet not shown: $(api /v1/robots)"
grep -q "vda-4: no factsheet from vehicle vda-4 yet: factsheetRequest" "$WORK/bridge.log" \
  && grep -q "instant action factsheetRequest" "$WORK/vda-4.log" \
  || fail "no factsheetRequest to vda-4: $(grep -i factsheet "$WORK/bridge.log" | tail -5)"
echo "vda-4's factsheet shown after factsheetRequest"
echo "vda-4 charged: task $(charging_task) $(task_field "$(charging_task)" status), battery $(api /v1/robots | sed 's/},{"id"/}\n{"id"/g' | grep '"id":"vda-4"' | grep -o '"battery":[0-9.]*')"

# The retained store: connection and factsheet of every vehicle, nothing else.
timeout 5 mosquitto_sub -h 127.0.0.1 -p $MQTT_PORT -q 1 -t 'uagv/#' --retained-only -W 2 \
  -F '%t %q %r %p' > "$WORK/retained.txt" 2>/dev/null
retained_ok=$(grep -c -E '^uagv/v2/roomwise/vda-[1234]/(connection|factsheet) [01] 1 ' "$WORK/retained.txt")
[[ $retained_ok -eq 8 && $(wc -l < "$WORK/retained.txt") -eq 8 ]] \
  || fail "retained messages: $(cut -c1-120 "$WORK/retained.txt")"
grep -q "uagv/v2/roomwise/$victim/connection 1 1 .*CONNECTIONBROKEN" "$WORK/retained.txt" \
  || fail "the last will of $victim is not retained: $(grep connection "$WORK/retained.txt")"

stop_pids
PIDS=()
"$BUILD/vda5050_bridge/roomwise-vda5050-validate" < "$WORK/capture.txt" > "$WORK/validate.txt"
rc=$?
tail -1 "$WORK/validate.txt"
factsheets=$(grep -c '^uagv/v2/roomwise/vda-[1234]/factsheet ' "$WORK/capture.txt")
[[ $factsheets -ge 4 ]] || fail "captured $factsheets factsheet messages, expected one per vehicle at least"
echo "captured factsheets: $factsheets (validated with the rest)"
[[ $rc -eq 0 ]] || fail "captured messages: $(head -20 "$WORK/validate.txt")"
cat "$WORK/retained.txt" | "$BUILD/vda5050_bridge/roomwise-vda5050-validate" | tail -1

cleanup
trap - EXIT
left=$(pgrep -f "$GRPC|$MQTT_PORT" | wc -l)
[[ $left -eq 0 ]] || { echo "FAIL: $left processes left over"; exit 1; }
echo "1 passed, 0 failed"
