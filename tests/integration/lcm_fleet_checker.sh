#!/bin/sh
# lcm_fleet_checker.sh FLEET_CHECK WORK: fleet_check on hand-made tracks, so that each of its checks is
# seen to fail: two discs overlapping, a rediscovery, an obstacle skipped that nobody had reported, a
# robot short of its goal, too few shared sightings; and to pass where a robot takes a place another
# one has left (its track ended) and on a clean run.
set -u
check=$1 dir=$2/fleet_checker
rm -rf "$dir" && mkdir -p "$dir" || exit 1
fail=0
# case NAME EXPECTED-EXIT [fleet_check options]: the tracks are $dir/NAME.1 and $dir/NAME.2
case_() {
    name=$1 want=$2
    shift 2
    rc=0
    out=$("$check" --radius 0.25 "$@" "$dir/$name.1" "$dir/$name.2" 2>&1) || rc=$?
    if [ "$rc" = "$want" ]; then
        echo "ok: $name: exit $rc: $(echo "$out" | grep -E 'OVERLAP|REDISCOVERY|UNREPORTED|did not reach|only' | head -n 1)"
    else
        echo "FAIL: $name: fleet_check exit $rc, expected $want"; echo "$out"; fail=1
    fi
}
# clean: robot 1 detects 101, robot 2 then sees it as reported; 1 m apart all along
printf 'P 1000 0 0\nD 1500 101 0\nP 2000 1 0\nG 3000 2 0\n' >"$dir/clean.1"
printf 'P 1000 0 1\nS 2500 101 0\nP 2000 1 1\nG 3000 2 1\n' >"$dir/clean.2"
case_ clean 0 --min-shared 1
case_ clean 1 --min-shared 2
# overlap: at t=2000 the two centres are 0.4 m apart (< 0.5)
printf 'P 1000 0 0\nP 2000 1 0\nG 3000 2 0\n' >"$dir/overlap.1"
printf 'P 1000 0 1\nP 2000 1 0.4\nG 3000 2 1\n' >"$dir/overlap.2"
case_ overlap 1
# robot 2 comes to where robot 1 stood only after robot 1's track ended: no overlap
printf 'P 1000 5 5\nG 2000 5 5\n' >"$dir/left.1"
printf 'P 1000 0 0\nP 2500 5 5\nG 3000 5 5\n' >"$dir/left.2"
case_ left 0
# ... and while it is still there (its last line later): an overlap
printf 'P 1000 5 5\nG 4000 5 5\n' >"$dir/stays.1"
cp "$dir/left.2" "$dir/stays.2"
case_ stays 1
# rediscovery: both detect 101
printf 'P 1000 0 0\nD 1500 101 0\nG 3000 2 0\n' >"$dir/redisc.1"
printf 'P 1000 0 5\nD 2500 101 0\nG 3000 2 5\n' >"$dir/redisc.2"
case_ redisc 1
# unreported: robot 2 skips 101 before anyone detected it
printf 'P 1000 0 0\nD 2600 101 0\nG 3000 2 0\n' >"$dir/unrep.1"
printf 'P 1000 0 5\nS 2500 101 0\nG 3000 2 5\n' >"$dir/unrep.2"
case_ unrep 1
# robot 2 short of its goal (no G line)
printf 'P 1000 0 0\nG 3000 2 0\n' >"$dir/nogoal.1"
printf 'P 1000 0 5\nP 3000 2 5\n' >"$dir/nogoal.2"
case_ nogoal 1
[ $fail = 0 ] && echo "PASS: fleet_check fails on each fault and passes the clean tracks"
exit $fail
