#!/bin/sh
# lcm_walls_daemon.sh DAEMON PROGRAM WORK URL: a daemon, then lcm_walls_daemon against it; the daemon
# must still be running at the end. Processes are killed on every exit path.
set -u
daemon=$1 prog=$2 work=$3 url=$4
mkdir -p "$work" || exit 1
dpid=""
cleanup() { if [ -n "$dpid" ]; then kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi; }
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
timeout -k 2 40 "$daemon" --lcm-url "$url" --exit-after 35 --status-hz 20 2>"$work/walls_daemon.log" &
dpid=$!
rc=0
timeout -k 2 30 "$prog" "$url" || rc=$?
echo "daemon log:"; grep -E "rejected|detection" "$work/walls_daemon.log" | head -n 8
if ! kill -0 "$dpid" 2>/dev/null; then echo "FAIL: vp_daemon died"; exit 1; fi
exit "$rc"
