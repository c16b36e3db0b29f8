#!/usr/bin/env bash
# The MQTT adapter both VDA 5050 binaries share, against a mosquitto that requires TLS and a
# username/password (loopback port 57110): a simulated vehicle with the right CA and password
# comes ONLINE (seen by a TLS subscriber); with a wrong password, or without TLS, it does not.
set -uo pipefail
BUILD=$1
SRC=$2
WORK=$(mktemp -d /tmp/roomwise-vda5050-tls.XXXXXX)
chmod 755 "$WORK"  # mosquitto started as root reads its files as user mosquitto
PORT=57110
PIDS=()
source "$SRC/tests/lib/stop_pids.sh"
cleanup() { stop_pids; rm -rf "$WORK"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in "$WORK"/*.log; do echo "--- $f"; tail -15 "$f"; done; exit 1; }
wait_for() {
  local deadline=$((SECONDS + $1)); shift
  until "$@"; do [[ $SECONDS -lt $deadline ]] || return 1; sleep 0.5; done
}

cd "$WORK"
openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj "/CN=roomwise test CA" \
  -keyout ca.key -out ca.crt 2>/dev/null || fail "CA"
openssl req -newkey rsa:2048 -nodes -subj "/CN=127.0.0.1" -keyout server.key -out server.csr 2>/dev/null
printf 'subjectAltName=IP:127.0.0.1\n' > san.ext
openssl x509 -req -in server.csr -CA ca.crt -CAkey ca.key -CAcreateserial -days 2 -extfile san.ext \
  -out server.crt 2>/dev/null || fail "server certificate"
mosquitto_passwd -c -b passwd fleet 's3cret pass' 2>/dev/null || fail "mosquitto_passwd"
chmod 644 server.key passwd ca.crt server.crt
cat > mosquitto.conf <<CONF
listener $PORT 127.0.0.1
cafile $WORK/ca.crt
certfile $WORK/server.crt
keyfile $WORK/server.key
password_file $WORK/passwd
allow_anonymous false
persistence false
CONF
mosquitto -c mosquitto.conf > mosquitto.log 2>&1 &
PIDS+=($!)
sleep 0.5

sub() {
  timeout 3 mosquitto_sub -h 127.0.0.1 -p $PORT --cafile ca.crt -u fleet -P 's3cret pass' \
    -t "uagv/v2/acme/$1/connection" -C 1 -W 2 2>/dev/null
}
vehicle() {
  "$BUILD/vda5050_bridge/roomwise-vda5050-vehicle" --broker-port $PORT --manufacturer acme \
    --serial-number "$1" --sim 127.0.0.1:57111 "${@:2}" > "$WORK/$1.log" 2>&1 &
  PIDS+=($!)
}
export ROOMWISE_BROKER_PASSWORD='s3cret pass'
vehicle good --broker-tls --broker-ca ca.crt --broker-username fleet
online() { sub good | grep -q '"connectionState":"ONLINE"'; }
wait_for 15 online || fail "vehicle with TLS and password did not come ONLINE"
echo "TLS + password: ONLINE"
ROOMWISE_BROKER_PASSWORD=wrong vehicle badpass --broker-tls --broker-ca ca.crt --broker-username fleet
vehicle plain --broker-username fleet
sleep 4
sub badpass | grep -q ONLINE && fail "a wrong password got through"
sub plain | grep -q ONLINE && fail "a plaintext connection got through"
grep -q "cannot connect\|did not answer" "$WORK/badpass.log" || fail "no connection error logged for the wrong password"
echo "wrong password and plaintext: refused"
cleanup
trap - EXIT
echo "1 passed, 0 failed"
