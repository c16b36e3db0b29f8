#!/usr/bin/env bash
# Every binary refuses an unknown flag with a message that names it (issue 20: roomwise-status
# once ignored unknown flags and ran with its defaults). No network: each must fail while
# parsing, before it connects or listens.
set -uo pipefail
B=$1
passed=0 failed=0
check() {  # name, binary, args...
    local name=$1; shift
    local out rc
    out=$(timeout 10 "$@" 2>&1); rc=$?
    if [[ $rc -eq 0 || $rc -eq 124 ]]; then
        echo "FAIL $name: exit $rc for $*: $out"; failed=$((failed + 1)); return
    fi
    if ! grep -qi "unknown" <<<"$out" || ! grep -q -- "--no-such-flag" <<<"$out"; then
        echo "FAIL $name: message does not name the unknown flag: $out"; failed=$((failed + 1))
        return
    fi
    echo "ok   $name: $(head -1 <<<"$out")"; passed=$((passed + 1))
}
check server   "$B/server/app/roomwise-server" --no-such-flag 1
check agent    "$B/robot_agent/roomwise-agent" --no-such-flag 1
check sim      "$B/simulator/roomwise-sim" --no-such-flag 1
check bridge   "$B/vda5050_bridge/roomwise-vda5050" --no-such-flag 1
check vehicle  "$B/vda5050_bridge/roomwise-vda5050-vehicle" --no-such-flag 1
check status   "$B/tools/roomwise-status" --server 127.0.0.1:1 --no-such-flag 1
check import   "$B/tools/roomwise-import" --no-such-flag 1
check predict  "$B/tools/roomwise-predict-eval" --no-such-flag 1
check eval     "$B/tools/roomwise-eval-metrics" learning --no-such-flag 1
# A value where no flag is expected is refused too.
out=$(timeout 10 "$B/tools/roomwise-status" --server 127.0.0.1:1 stray 2>&1)
if [[ $? -eq 2 ]] && grep -q stray <<<"$out"; then passed=$((passed + 1));
else echo "FAIL status: stray argument accepted: $out"; failed=$((failed + 1)); fi
echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
