#!/bin/sh
# lcm_resume.sh DAEMON FAKE_SENSOR WORK URL SCENARIO: the fake sensor killed (SIGKILL) mid-run, right
# after its first detection was answered, and restarted with --resume: it asks the daemon for the
# path from the robot's last known pose on the map the daemon holds, and goes on to the goal without
# collision from there (not from the scenario's start); the obstacle it sees again is answered as
# known (the daemon's duplicates), not added twice: nothing rejected.
set -u
daemon=$1 fake=$2 work=$3 url=$4 scn=$5
dir=$work/resume
rm -rf "$dir" && mkdir -p "$dir" || exit 1
dpid="" fpid=""
cleanup() {
    [ -n "$fpid" ] && kill -9 "$fpid" 2>/dev/null
    if [ -n "$dpid" ]; then kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
timeout -k 2 60 "$daemon" --lcm-url "$url" --exit-after 55 --status-hz 20 --journal "$dir/journal" \
    2>"$dir/daemon.log" &
dpid=$!
# slow enough (simulated 20x wall clock) to be killed between the first and the second detection
"$fake" "$scn" --lcm-url "$url" --timeout 5 --progress --speedup 20 --json "$dir/first.json" 2>"$dir/first.log" &
fpid=$!
i=0
while ! grep -q "new path" "$dir/first.log" && [ $i -lt 200 ]; do sleep 0.05; i=$((i + 1)); done
grep -q "new path" "$dir/first.log" || { cat "$dir/first.log"; echo "FAIL: no first detection"; exit 1; }
sleep 0.2
kill -9 "$fpid"; wait "$fpid" 2>/dev/null; fpid=""
grep -q "reached" "$dir/first.log" && { echo "FAIL: the first run ended before the kill"; exit 1; }
echo "killed the fake sensor after: $(grep 'detected obstacle' "$dir/first.log" | tail -n 1)"
rc=0
timeout -k 2 40 "$fake" "$scn" --lcm-url "$url" --timeout 5 --progress --resume --json "$dir/second.json" \
    2>"$dir/second.log" || rc=$?
cat "$dir/second.log"
[ "$rc" = 0 ] || { tail -n 5 "$dir/daemon.log"; echo "FAIL: the resumed run exited $rc"; exit 1; }
grep -q "resumed from the daemon's last pose" "$dir/second.log" || { echo "FAIL: not resumed"; exit 1; }
grep -q COLLISION "$dir/second.log" && { echo "FAIL: collision"; exit 1; }
kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; dpid=""
rej=$(sed -n 's/.*exit: [0-9]* handled, \([0-9]*\) rejected.*/\1/p' "$dir/daemon.log")
[ "$rej" = 0 ] || { grep rejected "$dir/daemon.log" | head; echo "FAIL: the daemon rejected $rej message(s)"; exit 1; }
# it went on from where the daemon last knew the robot to be, not from the scenario's start
first=$(sed -n 's/.*"trajectory":\[\[\([^]]*\)\].*/\1/p' "$dir/second.json" | tr -d ' ')
start=$(sed -n 's/.*"start": *\[\([^]]*\)\].*/\1/p' "$scn" | head -n 1 | tr -d ' ')
echo "resumed at [$first] (the scenario starts at [$start])"
[ -n "$first" ] && [ "$first" != "$start" ] && [ "$first" != "$(echo "$start" | sed 's/\.0\b//g')" ] ||
    { echo "FAIL: the resumed run started at the scenario's start, not at the robot's last pose"; exit 1; }
# an obstacle it had reported before the kill and sees again is answered as known, not added twice
dup=$(sed -n 's/.*, \([0-9]*\) duplicates answered.*/\1/p' "$dir/daemon.log")
echo "the daemon answered $dup detection(s) of obstacles it knew already (not applied twice)"
[ "${dup:-0}" -ge 1 ] || { echo "FAIL: the resumed sensor never met an obstacle the daemon knew: the test tested less"; exit 1; }
echo "PASS"
