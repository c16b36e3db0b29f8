#!/usr/bin/env bash
# The agent's flags (issue 14): ROOMWISE_SPEED is the server's clock speed; the agent once read
# it as its driving speed and drove at 60 m/s. Its driving speed is --drive-speed-mps, and
# --speed is an unknown flag to it.
set -uo pipefail
AGENT=$1/robot_agent/roomwise-agent
fail() { echo "FAIL: $*"; exit 1; }
help=$(ROOMWISE_SPEED=60 "$AGENT" --help 2>&1)
echo "$help" | grep -q -- "--drive-speed-mps" || fail "--help lists no --drive-speed-mps: $help"
echo "$help" | grep -q -- "--speed " && fail "--help still lists --speed: $help"
out=$("$AGENT" --speed 3 2>&1) && fail "--speed was accepted: $out"
echo "$out" | grep -qi "unknown" || fail "--speed: no 'unknown flag' error: $out"
echo "1 passed, 0 failed"
