#!/usr/bin/env bash
# Container test of the Roomwise fleet (issue 8), for a Debian 12 machine without a Docker
# engine or registry access: Podman + Debian's docker-compose 1.29 over Podman's Docker API.
#
#   docker/test.sh            (or: make test-containers; run as root)
#
# 1. setup   podman runc debootstrap docker-compose (apt, only when missing), /etc/containers/containers.conf
# 2. base    docker.io/library/debian:bookworm-slim made locally with debootstrap (kept once made)
# 3. images  db, server, simulator, agent from docker/Dockerfile (podman's layer cache: the
#            compile in the build stage runs only when the sources change)
# 4. up      podman system service + docker-compose: db, server, simulator, 3 agents (host network)
# 5. checks  via REST: 3 distinct robots, execute tasks run to completion, measurements arrive
# 6. down    compose down -v, leftover containers removed, the podman service stopped
#
# Ports (override via env): gRPC 53051, HTTP 18453, simulator 53061, PostgreSQL 55432.
# Other knobs: AGENTS=3 TASKS=3 TASK_TIMEOUT=240 KEEP_UP=1 (leave the fleet running, no teardown)
# BASE_ROOTFS=/var/tmp/roomwise-rootfs DEBIAN_MIRROR=<the mirror apt uses> BUILD_JOBS=<cores>.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD

export ROOMWISE_GRPC_PORT=${ROOMWISE_GRPC_PORT:-53051}
export ROOMWISE_HTTP_PORT=${ROOMWISE_HTTP_PORT:-18453}
export ROOMWISE_SIM_PORT=${ROOMWISE_SIM_PORT:-53061}
export ROOMWISE_DB_PORT=${ROOMWISE_DB_PORT:-55432}
export ROOMWISE_SPEED=${ROOMWISE_SPEED:-60}
export ROOMWISE_WORKLOAD_RATE=${ROOMWISE_WORKLOAD_RATE:-0}
export ROOMWISE_TAG=${ROOMWISE_TAG:-latest}
AGENTS=${AGENTS:-3}
TASKS=${TASKS:-3}
TASK_TIMEOUT=${TASK_TIMEOUT:-240}
KEEP_UP=${KEEP_UP:-0}
BASE_IMAGE=docker.io/library/debian:bookworm-slim
BASE_ROOTFS=${BASE_ROOTFS:-/var/tmp/roomwise-rootfs}
PROJECT=roomwise-ctest
COMPOSE_FILE_PATH=$ROOT/docker/compose.yaml
RUN_DIR=$(mktemp -d /tmp/roomwise-ctest.XXXXXX)
SOCK=$RUN_DIR/podman.sock
HTTP=http://127.0.0.1:$ROOMWISE_HTTP_PORT
SERVICE_PID=""
HEALTH_PID=""
T0=$(date +%s)
PHASE_START=$T0
PHASE=""
declare -a SUMMARY=()

log() { echo "test-containers: $*"; }
phase() {
  local now; now=$(date +%s)
  if [[ -n "$PHASE" ]]; then
    SUMMARY+=("$(printf '%-8s %4ss' "$PHASE" $((now - PHASE_START)))")
    log "phase '$PHASE' took $((now - PHASE_START)) s"
  fi
  PHASE=$1 PHASE_START=$now
  [[ -n "$PHASE" ]] && log "=== $PHASE"
  return 0
}
fail() { log "FAILED: $*"; exit 1; }
compose() { DOCKER_HOST=unix://$SOCK docker-compose -p "$PROJECT" -f "$COMPOSE_FILE_PATH" "$@"; }

[[ $(id -u) -eq 0 ]] || { echo "test-containers: run as root (podman, apt)" >&2; exit 2; }

cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  set +e
  if [[ $rc -ne 0 && -S "$SOCK" ]]; then
    log "logs of the failed run (last 30 lines per container):"
    for c in $(podman ps -a --filter "label=com.docker.compose.project=$PROJECT" --format '{{.Names}}' 2>/dev/null); do
      echo "----- $c"; podman logs --tail 30 "$c" 2>&1 || true
    done
  fi
  if [[ "$KEEP_UP" == 1 && $rc -eq 0 ]]; then
    log "KEEP_UP=1: fleet left running; stop: DOCKER_HOST=unix://$SOCK docker-compose -p $PROJECT -f docker/compose.yaml down -v; kill $SERVICE_PID"
    return
  fi
  phase down
  [[ -n "$HEALTH_PID" ]] && kill "$HEALTH_PID" 2>/dev/null && wait "$HEALTH_PID" 2>/dev/null
  if [[ -S "$SOCK" ]]; then
    timeout 120 env DOCKER_HOST=unix://$SOCK docker-compose -p "$PROJECT" -f "$COMPOSE_FILE_PATH" \
      down -v --remove-orphans -t 15 >/dev/null 2>&1 || log "compose down failed; removing by label"
  fi
  local left
  left=$(podman ps -aq --filter "label=com.docker.compose.project=$PROJECT" 2>/dev/null || true)
  [[ -n "$left" ]] && podman rm -f -t 5 $left >/dev/null 2>&1
  podman volume ls -q --filter "label=com.docker.compose.project=$PROJECT" 2>/dev/null \
    | xargs -r podman volume rm -f >/dev/null 2>&1 || true
  if [[ -n "$SERVICE_PID" ]]; then
    kill "$SERVICE_PID" 2>/dev/null || true
    for _ in $(seq 1 50); do kill -0 "$SERVICE_PID" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$SERVICE_PID" 2>/dev/null || true
  fi
  rm -rf "$RUN_DIR"
  phase ""
  log "phases: ${SUMMARY[*]/%/,} total $(( $(date +%s) - T0 )) s"
  if [[ $rc -eq 0 ]]; then log "PASSED"; else log "FAILED (exit $rc)"; fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# ---------------------------------------------------------------------------------------------
phase setup
need=()
for c in podman:podman runc:runc debootstrap:debootstrap docker-compose:docker-compose; do
  command -v "${c%%:*}" >/dev/null 2>&1 || need+=("${c##*:}")
done
if [[ ${#need[@]} -gt 0 ]]; then
  log "installing ${need[*]}"
  DEBIAN_FRONTEND=noninteractive timeout 900 apt-get install -y -qq "${need[@]}" >/dev/null \
    || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive timeout 900 apt-get install -y -qq "${need[@]}"; }
fi
if [[ ! -f /etc/containers/containers.conf ]] || ! grep -q 'runtime *= *"runc"' /etc/containers/containers.conf; then
  [[ -f /etc/containers/containers.conf ]] && cp /etc/containers/containers.conf /etc/containers/containers.conf.bak
  mkdir -p /etc/containers
  cat > /etc/containers/containers.conf <<'EOF'
[containers]
default_ulimits = ["nofile=20000:20000", "nproc=32768:32768"]

[engine]
runtime = "runc"
cgroup_manager = "cgroupfs"
events_logger = "file"
EOF
  log "wrote /etc/containers/containers.conf"
fi

# ---------------------------------------------------------------------------------------------
phase base
if podman image exists "$BASE_IMAGE"; then
  log "$BASE_IMAGE present"
else
  if [[ -z "${DEBIAN_MIRROR:-}" ]]; then
    # The mirror apt already uses (deb822 sources or a one-line list).
    DEBIAN_MIRROR=$(cat /etc/apt/sources.list.d/*.sources 2>/dev/null \
      | awk '/^URIs:/ && $2 ~ /debian\/?$/ && $2 !~ /security/ {print $2; exit}')
    [[ -n "$DEBIAN_MIRROR" ]] || DEBIAN_MIRROR=$(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null \
      | awk '$1 == "deb" && $3 == "bookworm" {print $2; exit}')
    [[ -n "$DEBIAN_MIRROR" ]] || DEBIAN_MIRROR=http://deb.debian.org/debian
  fi
  SECURITY_MIRROR=${SECURITY_MIRROR:-${DEBIAN_MIRROR%/debian}/debian-security}
  if [[ ! -x "$BASE_ROOTFS/usr/bin/apt-get" || ! -f "$BASE_ROOTFS/.roomwise-complete" ]]; then
    rm -rf "$BASE_ROOTFS"
    log "debootstrap --variant=minbase bookworm $BASE_ROOTFS $DEBIAN_MIRROR"
    timeout 1200 debootstrap --variant=minbase bookworm "$BASE_ROOTFS" "$DEBIAN_MIRROR" >"$RUN_DIR/debootstrap.log" 2>&1 \
      || { tail -20 "$RUN_DIR/debootstrap.log"; fail "debootstrap"; }
    cat > "$BASE_ROOTFS/etc/apt/sources.list" <<EOF
deb $DEBIAN_MIRROR bookworm main
deb $DEBIAN_MIRROR bookworm-updates main
deb $SECURITY_MIRROR bookworm-security main
EOF
    rm -rf "$BASE_ROOTFS"/var/cache/apt/archives/*.deb "$BASE_ROOTFS"/var/lib/apt/lists/*
    touch "$BASE_ROOTFS/.roomwise-complete"
  fi
  tar -C "$BASE_ROOTFS" --exclude=./.roomwise-complete -c . \
    | podman import --change 'ENV PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin' \
        --change 'CMD ["/bin/bash"]' - localhost/debian:bookworm >/dev/null
  podman tag localhost/debian:bookworm "$BASE_IMAGE"
  log "imported $BASE_IMAGE"
fi

# ---------------------------------------------------------------------------------------------
phase images
for target in db server simulator agent; do
  t=$(date +%s)
  timeout 3600 podman build --pull=never --network host --format docker \
    -f docker/Dockerfile --ignorefile docker/Dockerfile.dockerignore \
    ${BUILD_JOBS:+--build-arg BUILD_JOBS=$BUILD_JOBS} \
    --target "$target" -t "localhost/roomwise/$target:$ROOMWISE_TAG" . >"$RUN_DIR/build-$target.log" 2>&1 \
    || { tail -40 "$RUN_DIR/build-$target.log"; fail "podman build --target $target"; }
  log "image localhost/roomwise/$target:$ROOMWISE_TAG ($(( $(date +%s) - t )) s, $(podman image inspect --format '{{.Size}}' "localhost/roomwise/$target:$ROOMWISE_TAG" | awk '{printf "%.0f MB", $1/1e6}'))"
done

# ---------------------------------------------------------------------------------------------
phase up
for port in "$ROOMWISE_GRPC_PORT" "$ROOMWISE_HTTP_PORT" "$ROOMWISE_SIM_PORT" "$ROOMWISE_DB_PORT"; do
  if (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then fail "port $port on 127.0.0.1 is in use"; fi
done
podman system service --time=0 "unix://$SOCK" >"$RUN_DIR/podman-service.log" 2>&1 &
SERVICE_PID=$!
for _ in $(seq 1 100); do [[ -S "$SOCK" ]] && break; sleep 0.1; done
[[ -S "$SOCK" ]] || fail "podman system service did not create $SOCK"
# Leftovers of an interrupted earlier run.
compose down -v --remove-orphans -t 5 >/dev/null 2>&1 || true
# Podman runs health checks from systemd timers; without systemd nobody runs them, so the
# db's pg_isready check is driven from here (harmless where systemd does it too).
(
  while true; do
    for c in $(podman ps -q --filter "label=com.docker.compose.project=$PROJECT" \
                 --filter "label=com.docker.compose.service=db" 2>/dev/null); do
      podman healthcheck run "$c" >/dev/null 2>&1 || true
    done
    sleep 1
  done
) &
HEALTH_PID=$!
timeout 300 env DOCKER_HOST=unix://$SOCK docker-compose -p "$PROJECT" -f "$COMPOSE_FILE_PATH" \
  up -d --no-build --scale agent="$AGENTS" || fail "docker-compose up"
compose ps
ready=0
for _ in $(seq 1 300); do
  if curl -sf "$HTTP/readyz" >/dev/null 2>&1; then ready=1; break; fi
  sleep 0.2
done
[[ $ready == 1 ]] || fail "server not ready at $HTTP/readyz within 60 s"
log "server ready at $HTTP"

# ---------------------------------------------------------------------------------------------
phase checks
json() { python3 -c "import json,sys; d=json.load(sys.stdin); $1"; }
robots=0
for _ in $(seq 1 120); do
  robots=$(curl -sf "$HTTP/v1/robots" | json 'print(len({r["id"] for r in d.get("robots",[]) if r.get("connected")}))' 2>/dev/null || echo 0)
  [[ "$robots" -ge "$AGENTS" ]] && break
  sleep 0.5
done
curl -sf "$HTTP/v1/robots" | json 'print("robots:", ", ".join(sorted(r["id"] for r in d.get("robots",[]))))' || true
[[ "$robots" -ge "$AGENTS" ]] || fail "$robots of $AGENTS distinct robots connected within 60 s"
log "$robots distinct robots connected"

ids=()
for i in $(seq 0 $((TASKS - 1))); do
  body='{"target":{"x":9.4,"y":13},"priority":3}'
  resp=$(curl -sf -XPOST "$HTTP/v1/tasks" -H 'Content-Type: application/json' -d "$body") \
    || fail "POST /v1/tasks $body"
  id=$(echo "$resp" | json 'print(d["id"])')
  ids+=("$id")
  log "submitted task $id $body"
done
deadline=$(( $(date +%s) + TASK_TIMEOUT ))
pending=("${ids[@]}")
while [[ ${#pending[@]} -gt 0 ]]; do
  next=()
  for id in "${pending[@]}"; do
    st=$(curl -sf "$HTTP/v1/tasks/$id" | json 'print(d.get("status",""), d.get("robotId",""))' 2>/dev/null || echo "?")
    case "$st" in
      TASK_STATUS_RAN_TO_COMPLETION*) log "task $id completed (${st#* })" ;;
      TASK_STATUS_ERROR*|TASK_STATUS_CANCELED*) fail "task $id ended as $st" ;;
      *) next+=("$id") ;;
    esac
  done
  pending=("${next[@]+"${next[@]}"}")
  [[ ${#pending[@]} -eq 0 ]] && break
  [[ $(date +%s) -lt $deadline ]] || fail "tasks ${pending[*]} not completed within ${TASK_TIMEOUT} s"
  sleep 1
done
log "all $TASKS execute tasks ran to completion"

meas=0
for _ in $(seq 1 60); do
  meas=$(curl -sf "$HTTP/v1/measurements?pageSize=100" | json 'print(len(d.get("measurements",[])))' 2>/dev/null || echo 0)
  [[ "$meas" -gt 0 ]] && break
  sleep 1
done
[[ "$meas" -gt 0 ]] || fail "no door measurements within 60 s"
curl -sf "$HTTP/v1/measurements?pageSize=100" \
  | json 'm=d["measurements"]; print("measurements (first page):", len(m), "from robots", sorted({x["robotId"] for x in m}))'
phase ""
