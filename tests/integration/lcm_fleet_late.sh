#!/bin/sh
# lcm_fleet_late.sh DAEMON FAKE_SENSOR FLEET_CHECK WORK URL FIRST LATE: a robot that joins late.
# Robot 1 (FIRST) drives alone and detects the unknown obstacles, then stays parked at its goal
# (--linger: its pose goes on). Only then robot 3 (LATE) starts, its daemon and its sensor new: its
# first pose makes robot 1's daemon publish its snapshot (VOROPLAN_R1_SHARED); robot 3 must see every
# obstacle robot 1 found as already reported (none detected again), reach its goal, and never touch
# robot 1's disc (fleet_check); its daemon must have applied them (its exit line).
set -u
daemon=$1 fake=$2 check=$3 work=$4 url=$5 first=$6 late=$7
dir=$work/fleet_late
rm -rf "$dir" && mkdir -p "$dir" || exit 1
pids=""
trap 'for p in $pids; do kill $p 2>/dev/null; done; wait 2>/dev/null' EXIT
"$daemon" --fleet 1 --lcm-url "$url" --quiet --exit-after 80 2>"$dir/d1.log" &
pids="$pids $!"
sleep 0.3
timeout 70 "$fake" "$first" --fleet 1 --lcm-url "$url" --speedup 4 --pose-every 2 --linger 14 \
    --track "$dir/t1.txt" --json "$dir/j1.json" 2>"$dir/s1.log" &
f1=$!
i=0
while ! grep -q '^G' "$dir/t1.txt" 2>/dev/null; do
    i=$((i + 1)); [ $i -gt 600 ] && { echo "FAIL: robot 1 did not reach its goal"; tail -n 3 "$dir/s1.log"; exit 1; }
    sleep 0.05
done
found=$(grep -c '^D' "$dir/t1.txt")
echo "robot 1 at its goal, $found obstacle(s) detected; robot 3 starts now"
"$daemon" --fleet 3 --lcm-url "$url" --quiet --exit-after 60 2>"$dir/d3.log" &
d3=$!
pids="$pids $d3"
sleep 0.3
rc=0
timeout 50 "$fake" "$late" --fleet 3 --lcm-url "$url" --speedup 4 --pose-every 2 --linger 0.5 \
    --track "$dir/t3.txt" --json "$dir/j3.json" 2>"$dir/s3.log" || rc=$?
kill "$d3" 2>/dev/null; wait "$d3" 2>/dev/null
wait "$f1"
tail -n 1 "$dir/s3.log"
grep 'exit:' "$dir/d3.log" | sed 's/^vp_daemon: exit:/robot 3 daemon:/'
fail=0
[ "$rc" = 0 ] || { echo "FAIL: robot 3: vp_fake_sensor exited $rc"; tail -n 5 "$dir/s3.log"; fail=1; }
[ "$found" -ge 1 ] || { echo "FAIL: robot 1 detected nothing: the test tests nothing"; fail=1; }
# robot 3's daemon itself took them in (from robot 1's snapshot: its only source, robot 1's
# detections were sent before it started), not only robot 3's sensor
got=$(sed -n 's/.*fleet: \([0-9]*\) shared applied.*/\1/p' "$dir/d3.log")
[ "${got:-0}" -ge "$found" ] || { echo "FAIL: robot 3's daemon applied ${got:-no} shared obstacle(s), expected $found"; fail=1; }
"$check" --radius 0.25 --min-shared "$found" "$dir/t1.txt" "$dir/t3.txt" || fail=1
[ $fail = 0 ] && echo "PASS: the late robot got all $found obstacle(s) from the snapshot and rediscovered none"
exit $fail
