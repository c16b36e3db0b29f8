#!/usr/bin/env bash
# Security end to end (docs/security.md): a real server (embedded PostgreSQL) with TLS on gRPC
# and HTTP, robot client certificates (mutual TLS), bearer tokens and a low rate limit, plus a
# real simulator and agent connecting with their TLS/token flags. The CA, the certificates and
# the tokens are made here with openssl and removed at the end (never committed).
# Checks: roles (viewer lists but cannot submit, operator submits, a robot token cannot list),
# 401 + WWW-Authenticate / UNAUTHENTICATED without a token, robot identity from the certificate
# (a certificate for robot-a cannot say Hello as robot-b; no certificate, a token or a foreign
# CA's certificate is refused), plaintext against the TLS port fails, the rate limit answers 429
# with Retry-After (gRPC: RESOURCE_EXHAUSTED with retry-after trailing metadata) and recovers,
# health and metrics stay open, and auth off refuses a non-loopback address.
set -uo pipefail
BUILD=$1
SRC=$2
WORK=$(mktemp -d /tmp/roomwise-security.XXXXXX)
chmod 755 "$WORK"
GRPC=127.0.0.1:50351 HTTP=127.0.0.1:18351 SIM=127.0.0.1:50361 PG_PORT=54351
PROBE=$BUILD/tests/integration/security/roomwise_security_probe
PIDS=()
CHECKS=0
log() { echo "[$(date +%T)] $*"; }
fail() {
  echo "FAIL: $*"
  for f in "$WORK"/*.log; do [[ -f $f ]] && { echo "--- $f"; tail -15 "$f"; }; done
  exit 1
}
source "$SRC/tests/lib/stop_pids.sh"
cleanup() {
  stop_pids
  rm -rf "$WORK"
}
trap cleanup EXIT
# expect WHAT WANTED GOT: one check.
expect() {
  [[ $3 == "$2"* ]] || fail "$1: expected '$2', got '$3'"
  CHECKS=$((CHECKS + 1))
}
command -v openssl >/dev/null || fail "openssl is not installed (scripts/install-deps)"

# ---- throwaway PKI and tokens ---------------------------------------------------------------
cd "$WORK"
newkey() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2>/dev/null; }
# sign NAME CN EXT CA: certificate NAME.pem for key NAME.key, signed by CA.{pem,key}
sign() {
  newkey "$1.key"
  openssl req -new -key "$1.key" -subj "/CN=$2" -out "$1.csr" 2>/dev/null
  printf '%s\n' "$3" > "$1.ext"
  openssl x509 -req -in "$1.csr" -CA "$4.pem" -CAkey "$4.key" -CAcreateserial -days 1 \
    -extfile "$1.ext" -out "$1.pem" 2>/dev/null || fail "openssl: signing $1"
}
mkca() {
  newkey "$1.key"
  openssl req -x509 -new -key "$1.key" -subj "/CN=$2" -days 1 -out "$1.pem" 2>/dev/null \
    || fail "openssl: CA $1"
}
mkca ca "roomwise test CA"
mkca rogue "some other CA"
sign server localhost "subjectAltName=IP:127.0.0.1,DNS:localhost" ca
sign robot-a robot-a $'subjectAltName=DNS:robot-a\nextendedKeyUsage=clientAuth' ca
sign rogue-b robot-b $'subjectAltName=DNS:robot-b\nextendedKeyUsage=clientAuth' rogue
tok() { openssl rand -hex 16; }
T_OPERATOR=$(tok) T_VIEWER=$(tok) T_ROBOT=$(tok) T_SIM=$(tok) T_FLOOD=$(tok)
digest() { printf %s "$1" | sha256sum | cut -d' ' -f1; }
cat > tokens.yaml <<YAML
tokens:
  - {name: alice, role: operator, sha256: $(digest "$T_OPERATOR")}
  - {name: vic, role: viewer, sha256: $(digest "$T_VIEWER")}
  - {name: robot-z, role: robot, sha256: $(digest "$T_ROBOT")}
  - {name: simulator, role: operator, sha256: $(digest "$T_SIM")}
  - {name: flooder, role: viewer, sha256: $(digest "$T_FLOOD")}
YAML
grep -q "$T_OPERATOR" tokens.yaml && fail "the tokens file holds a token in clear"
cd "$SRC"

# ---- auth off refuses a non-loopback address (before it starts anything) ---------------------
out=$("$BUILD/server/app/roomwise-server" --data-dir "$WORK/never" --grpc-listen 0.0.0.0:50352 \
      --http-listen 127.0.0.1:18352 2>&1)
rc=$?
[[ $rc -ne 0 ]] || fail "auth off on 0.0.0.0 started"
expect "auth off on 0.0.0.0" "yes" "$(grep -q 'auth is off' <<< "$out" && echo yes)"
[[ -d $WORK/never/pgdata ]] && fail "auth off on 0.0.0.0 started the database first"

# ---- the server -------------------------------------------------------------------------------
"$BUILD/server/app/roomwise-server" --data-dir "$WORK/data" --embedded-pg-port $PG_PORT \
  --grpc-listen "$GRPC" --http-listen "$HTTP" --speed 30 \
  --tls-cert "$WORK/server.pem" --tls-key "$WORK/server.key" --tls-client-ca "$WORK/ca.pem" \
  --tokens-file "$WORK/tokens.yaml" --rate-limit 5 --rate-burst 10 > "$WORK/server.log" 2>&1 &
PIDS+=($!)
C=(curl -s --max-time 10 --cacert "$WORK/ca.pem")
code() { "${C[@]}" -o "$WORK/body" -w '%{http_code}' "$@"; }
URL=https://$HTTP
for _ in $(seq 1 300); do [[ $(code "$URL/readyz") == 200 ]] && break; sleep 0.2; done
[[ $(code "$URL/readyz") == 200 ]] || fail "server not ready over HTTPS"
grep -q "auth is on: 5 token(s), robots by client certificate" "$WORK/server.log" \
  || fail "no 'auth is on' line in the server log"
log "server up: gRPC+TLS $GRPC, HTTPS $HTTP"

# ---- open endpoints ---------------------------------------------------------------------------
expect "/livez without token" 200 "$(code "$URL/livez")"
expect "/metrics without token" 200 "$(code "$URL/metrics")"
expect "plain HTTP against HTTPS" 000 "$(curl -s --max-time 5 -o /dev/null -w '%{http_code}' "http://$HTTP/livez")"

# ---- REST: tokens and roles -------------------------------------------------------------------
expect "list without token" 401 "$(code "$URL/v1/tasks")"
expect "401 body" '{"error":{"code":401' "$(cat "$WORK/body")"
hdr=$("${C[@]}" -D - -o /dev/null "$URL/v1/tasks" | tr -d '\r')
expect "WWW-Authenticate" "yes" "$(grep -qi '^WWW-Authenticate: Bearer' <<< "$hdr" && echo yes)"
expect "list with a wrong token" 401 "$(code -H "Authorization: Bearer $(tok)" "$URL/v1/tasks")"
expect "viewer lists" 200 "$(code -H "Authorization: Bearer $T_VIEWER" "$URL/v1/tasks")"
BODY='{"target":{"x":5,"y":10},"priority":3,"description":"security"}'
expect "viewer submits" 403 "$(code -H "Authorization: Bearer $T_VIEWER" -XPOST -d "$BODY" "$URL/v1/tasks")"
expect "403 status" "yes" "$(grep -q '"status":"PERMISSION_DENIED"' "$WORK/body" && echo yes)"
expect "viewer updates weights" 403 "$(code -H "Authorization: Bearer $T_VIEWER" -XPUT -d '{}' "$URL/v1/weights")"
expect "operator submits" 200 "$(code -H "Authorization: Bearer $T_OPERATOR" -XPOST -d "$BODY" "$URL/v1/tasks")"
TASK=$(grep -o '"id":"[0-9]*"' "$WORK/body" | head -1 | grep -o '[0-9]*')
[[ -n $TASK ]] || fail "operator submit returned no task id: $(cat "$WORK/body")"
expect "robot token lists tasks" 403 "$(code -H "Authorization: Bearer $T_ROBOT" "$URL/v1/tasks")"
expect "dashboard stream without token" 401 "$(code "$URL/events")"
expect "ground truth without token" 401 "$(code "$URL/truth.json")"
ev=$("${C[@]}" -N --max-time 3 "$URL/events?token=$T_VIEWER" 2>/dev/null | head -c 200)
expect "dashboard stream with ?token=" "data: {" "$ev"
log "REST roles ok"

# ---- gRPC: the same check -------------------------------------------------------------------
P=("$PROBE" --server "$GRPC" --tls-ca "$WORK/ca.pem")
expect "gRPC plaintext against TLS" UNAVAILABLE "$("$PROBE" --server "$GRPC" list)"
expect "gRPC list without token" UNAUTHENTICATED "$("${P[@]}" list)"
expect "gRPC viewer lists" OK "$("${P[@]}" --token "$T_VIEWER" list)"
expect "gRPC viewer submits" "PERMISSION_DENIED 'vic' (role viewer) may not call" "$("${P[@]}" --token "$T_VIEWER" submit)"
expect "gRPC operator submits" OK "$("${P[@]}" --token "$T_OPERATOR" submit)"
expect "gRPC robot token lists" PERMISSION_DENIED "$("${P[@]}" --token "$T_ROBOT" list)"

# ---- robots: identity from the client certificate --------------------------------------------
A=("${P[@]}" --tls-client-cert "$WORK/robot-a.pem" --tls-client-key "$WORK/robot-a.key")
expect "robot-a says hello as robot-a" "OK welcome robot-a" "$("${A[@]}" hello robot-a)"
expect "robot-a says hello as robot-b" "PERMISSION_DENIED robot id 'robot-b' does not match the stream's client certificate ('robot-a')" \
  "$("${A[@]}" hello robot-b)"
expect "robot without certificate" "UNAUTHENTICATED robot streams need a client certificate" "$("${P[@]}" hello robot-a)"
expect "robot token without certificate" UNAUTHENTICATED "$("${P[@]}" --token "$T_ROBOT" hello robot-z)"
rogue=$("${P[@]}" --tls-client-cert "$WORK/rogue-b.pem" --tls-client-key "$WORK/rogue-b.key" hello robot-b)
[[ $rogue == OK* ]] && fail "a certificate of a foreign CA was accepted"
CHECKS=$((CHECKS + 1))
expect "robot certificate lists tasks" PERMISSION_DENIED "$("${A[@]}" list)"
log "robot identities ok"

# ---- the real simulator and agent over TLS -------------------------------------------------
"$BUILD/simulator/roomwise-sim" --server "$GRPC" --listen "$SIM" --tls-ca "$WORK/ca.pem" \
  --schedule simulator/worlds/office/door_schedule.yaml --seed 3 > "$WORK/sim.log" 2>&1 &
PIDS+=($!)
sleep 1
grep -q "credentials are missing" "$WORK/sim.log" || fail "the simulator without a token was not refused"
CHECKS=$((CHECKS + 1))
kill -TERM "${PIDS[-1]}"; wait "${PIDS[-1]}" 2>/dev/null
ROOMWISE_TOKEN=$T_SIM "$BUILD/simulator/roomwise-sim" --server "$GRPC" --listen "$SIM" \
  --tls-ca "$WORK/ca.pem" --schedule simulator/worlds/office/door_schedule.yaml --seed 3 \
  >> "$WORK/sim.log" 2>&1 &
PIDS+=($!)
"$BUILD/robot_agent/roomwise-agent" --server "$GRPC" --sim "$SIM" --robot-id robot-a \
  --tls-ca "$WORK/ca.pem" --tls-client-cert "$WORK/robot-a.pem" --tls-client-key "$WORK/robot-a.key" \
  > "$WORK/agent-a.log" 2>&1 &
PIDS+=($!)
"$BUILD/robot_agent/roomwise-agent" --server "$GRPC" --sim "$SIM" --robot-id robot-b \
  --tls-ca "$WORK/ca.pem" --tls-client-cert "$WORK/robot-a.pem" --tls-client-key "$WORK/robot-a.key" \
  > "$WORK/agent-b.log" 2>&1 &
PIDS+=($!)
connected=""
for _ in $(seq 1 100); do
  connected=$("${C[@]}" -H "Authorization: Bearer $T_VIEWER" "$URL/v1/robots" \
    | sed 's/},{"id"/}\n{"id"/g' | grep '"id":"robot-a"' | grep '"connected":true')
  [[ -n $connected ]] && break
  sleep 0.3
done
[[ -n $connected ]] || fail "the agent with robot-a's certificate did not connect"
CHECKS=$((CHECKS + 1))
grep -q "serving DoorSensors" "$WORK/sim.log" || fail "the simulator with an operator token did not start"
CHECKS=$((CHECKS + 1))
for _ in $(seq 1 50); do grep -q "does not match" "$WORK/agent-b.log" && break; sleep 0.2; done
grep -q "does not match the stream's client certificate" "$WORK/agent-b.log" \
  || fail "the agent saying robot-b with robot-a's certificate was not refused"
"${C[@]}" -H "Authorization: Bearer $T_VIEWER" "$URL/v1/robots" | grep -q '"id":"robot-b"' \
  && fail "robot-b appeared in the fleet"
CHECKS=$((CHECKS + 2))
log "simulator and agent over TLS ok"

# ---- rate limit: 429 with Retry-After, then recovery --------------------------------------
urls=()
for _ in $(seq 1 60); do urls+=(-o /dev/null "$URL/v1/rooms"); done  # one connection, back to back
codes=$("${C[@]}" -H "Authorization: Bearer $T_FLOOD" -w '%{http_code}\n' "${urls[@]}")
n200=$(grep -c '^200$' <<< "$codes") n429=$(grep -c '^429$' <<< "$codes")
log "flood of 60 requests: $n200 x 200, $n429 x 429"
[[ $n429 -gt 0 ]] || fail "60 requests at once within a burst of 10 were all accepted"
[[ $n200 -ge 10 ]] || fail "fewer than the burst (10) were accepted: $n200"
hdr=$("${C[@]}" -H "Authorization: Bearer $T_FLOOD" -D - -o "$WORK/body" "$URL/v1/rooms" | tr -d '\r')
if grep -q '^HTTP/1.1 429' <<< "$hdr"; then
  expect "Retry-After" "yes" "$(grep -qi '^Retry-After: [1-9]' <<< "$hdr" && echo yes)"
  expect "429 status" "yes" "$(grep -q '"status":"RESOURCE_EXHAUSTED"' "$WORK/body" && echo yes)"
fi
expect "another client is not limited" 200 "$(code -H "Authorization: Bearer $T_VIEWER" "$URL/v1/rooms")"
sleep 2.5  # 5 per second refill the bucket
expect "recovered after the pause" 200 "$(code -H "Authorization: Bearer $T_FLOOD" "$URL/v1/rooms")"
flood=$("${P[@]}" --token "$T_FLOOD" flood 60)
log "gRPC flood of 60 calls: $flood"
[[ $flood =~ exhausted=([0-9]+) ]] && [[ ${BASH_REMATCH[1]} -gt 0 ]] || fail "gRPC flood not limited: $flood"
expect "gRPC retry-after trailer" "yes" "$([[ $flood =~ retry-after=[1-9] ]] && echo yes)"
log "rate limit ok"

grep -q "$T_OPERATOR\|$T_VIEWER" "$WORK"/*.log && fail "a token appears in a log"
kill -0 "${PIDS[0]}" 2>/dev/null || fail "the server died"
log "PASS: $CHECKS checks"
