#!/bin/sh
# lcm_fleet_journal.sh DAEMON FAKE_SENSOR WORK URL SCENARIO1 SCENARIO2: regress_fleet_journal_snapshot.
# Two robots of a fleet (vp_daemon --fleet K --journal, a small --journal-max-bytes so that the
# journal is replaced by snapshots while the other robot's disc is in the map), each driven by
# vp_fake_sensor --fleet K. Then each journal replayed as the restarted daemon would replay it
# (`vp_daemon --fleet K --journal FILE --journal-check`): it must be valid and rebuild a map.
# The bug: a snapshot held the other robots' discs (ids from 2000000000 on, refused from any message
# in fleet mode), so the replay refused the snapshot and stopped at its first record: a restarted
# fleet daemon had lost everything (the file moved to FILE.bad). Exit 0, or 1 with the reason.
set -u
daemon=$1 fake=$2 work=$3 url=$4 scn1=$5 scn2=$6
dir=$work/fleet_journal
rm -rf "$dir" && mkdir -p "$dir" || exit 1
pids=""
cleanup() { for p in $pids; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; }
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
for k in 1 2; do
    timeout -k 2 60 "$daemon" --fleet "$k" --lcm-url "$url" --journal "$dir/j$k" --journal-max-bytes 3000 \
        --exit-after 55 2>"$dir/d$k.log" &
    pids="$pids $!"
done
sleep 0.5
timeout -k 2 50 "$fake" "$scn1" --fleet 1 --lcm-url "$url" --speedup 4 --pose-every 2 --timeout 10 --linger 1.5 \
    2>"$dir/s1.log" >/dev/null &
s1=$!
rc2=0
timeout -k 2 50 "$fake" "$scn2" --fleet 2 --lcm-url "$url" --speedup 4 --pose-every 2 --timeout 10 --linger 1.5 \
    2>"$dir/s2.log" >/dev/null || rc2=$?
rc1=0
wait "$s1" || rc1=$?
[ "$rc1" = 0 ] && [ "$rc2" = 0 ] || { tail -n 3 "$dir/s1.log" "$dir/s2.log"; echo "FAIL: a sensor exited $rc1 / $rc2"; exit 1; }
cleanup
pids=""
fail=0
for k in 1 2; do
    snaps=$(grep -c "journal: snapshot of" "$dir/d$k.log")
    out=$("$daemon" --fleet "$k" --journal "$dir/j$k" --journal-check 2>"$dir/check$k.log")
    echo "robot $k: $snaps snapshots written; $out"
    [ "$snaps" -ge 1 ] || { echo "FAIL: robot $k: no snapshot was written: the test tested nothing"; fail=1; }
    case "$out" in
        *", ok, "*"map built"*) ;;
        *) cat "$dir/check$k.log"; echo "FAIL: robot $k: its journal does not replay as a fleet daemon's"; fail=1 ;;
    esac
    n=$(printf '%s\n' "$out" | sed -n 's/.* \([0-9]*\) records replayed.*/\1/p')
    [ "${n:-0}" -ge 1 ] || { echo "FAIL: robot $k: nothing replayed"; fail=1; }
    if grep -q "rejected" "$dir/check$k.log"; then
        grep rejected "$dir/check$k.log" | head -n 3; echo "FAIL: robot $k: the replay rejected a record"; fail=1
    fi
done
[ "$fail" = 0 ] && echo "PASS" || exit 1
