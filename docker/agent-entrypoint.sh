#!/bin/sh
# roomwise-agent in a container. The agent's own default robot id is robot-$HOSTNAME; with
# `network_mode: host` every replica would share the host's name, so when the hostname is not
# the container's own, the id comes from the container id (stable across restarts), which the
# runtime bind-mounts as /etc/hostname (.../containers/<id>/... in /proc/self/mountinfo).
# ROOMWISE_ROBOT_ID (or --robot-id) always wins.
set -eu
if [ -z "${ROOMWISE_ROBOT_ID:-}" ]; then
  cid=$(sed -n 's#.* \([^ ]*containers/\([0-9a-f]\{12\}\)[0-9a-f]*/[^ ]*hostname\) /etc/hostname .*#\2#p' \
        /proc/self/mountinfo | head -n1)
  host=$(cat /etc/hostname 2>/dev/null || hostname)
  case "$host" in
    "$cid"*) ;;                                   # private UTS: the agent's default is fine
    *) if [ -n "$cid" ]; then export ROOMWISE_ROBOT_ID="robot-$cid"; fi ;;
  esac
fi
exec /usr/local/bin/roomwise-agent "$@"
