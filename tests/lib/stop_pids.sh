# Sourced by the end-to-end scripts: stop_pids stops every process in the PIDS array, newest
# first: SIGTERM to all, then up to 10 s each to exit, then SIGKILL.
stop_pids() {
  local i pid
  for ((i=${#PIDS[@]}-1; i>=0; i--)); do kill -TERM "${PIDS[$i]}" 2>/dev/null; done
  for pid in "${PIDS[@]}"; do
    for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
  done
  wait 2>/dev/null
}
