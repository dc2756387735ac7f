#!/bin/sh
# lcm_hostile.sh DAEMON HOSTILE WORK URL SCENARIO: a daemon (with --journal), then the hostile publisher
# against it; the daemon must still be running at the end, and its journal (only what it accepted)
# must replay whole without a rejection. Processes are killed on every exit path.
set -u
daemon=$1 hostile=$2 work=$3 url=$4 scn=$5
mkdir -p "$work" || exit 1
dpid=""
cleanup() { if [ -n "$dpid" ]; then kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi; }
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
rm -f "$work/hostile.jnl" "$work/hostile.jnl.bad"
timeout -k 2 100 "$daemon" --lcm-url "$url" --exit-after 95 --status-hz 20 --quiet --journal "$work/hostile.jnl" \
    2>"$work/hostile_daemon.log" &
dpid=$!
rc=0
timeout -k 2 90 "$hostile" "$url" "$scn" || rc=$?
echo "daemon log: $(grep -c rejected "$work/hostile_daemon.log") rejection lines, e.g.:"
grep rejected "$work/hostile_daemon.log" | awk '!seen[$3 $4]++' | head -n 12
if ! kill -0 "$dpid" 2>/dev/null; then echo "FAIL: vp_daemon died"; exit 1; fi
kill "$dpid"; wait "$dpid" 2>/dev/null; dpid=""
# the journal holds only what was accepted: it replays whole, nothing in it is rejected
out=$("$daemon" --journal "$work/hostile.jnl" --journal-check 2>"$work/hostile_check.log")
echo "$out"
case "$out" in *", ok, "*"map built"*) ;; *) cat "$work/hostile_check.log"; echo "FAIL: the journal does not replay"; exit 1 ;; esac
if grep -q rejected "$work/hostile_check.log"; then
    grep rejected "$work/hostile_check.log" | head -n 5; echo "FAIL: a journaled record is rejected on replay"; exit 1
fi
exit "$rc"
