#!/bin/sh
# lcm_fleet_isolated.sh DAEMON FAKE_SENSOR FLEET_CHECK WORK URL SCENARIO1 SCENARIO2: the control of
# integration.fleet.*: the corridor's two robots with the fleet cut (each daemon and sensor on a
# fleet base of its own, so that no robot hears another's detections or poses). fleet_check must
# then find overlapping discs and rediscoveries: the checker and the scenario can fail.
set -u
daemon=$1 fake=$2 check=$3 work=$4 url=$5
shift 5
dir=$work/fleet_isolated
rm -rf "$dir" && mkdir -p "$dir" || exit 1
pids=""
trap 'for p in $pids; do kill $p 2>/dev/null; done; wait 2>/dev/null' EXIT
k=0
for scn in "$@"; do
    k=$((k + 1))
    "$daemon" --fleet $k --fleet-base "ALONE$k" --prefix "VOROPLAN_R${k}_" --lcm-url "$url" --quiet --exit-after 60 \
        2>"$dir/d$k.log" &
    pids="$pids $!"
done
sleep 0.3
fps="" k=0
for scn in "$@"; do
    k=$((k + 1))
    timeout 50 "$fake" "$scn" --fleet $k --fleet-base "ALONE$k" --prefix "VOROPLAN_R${k}_" --lcm-url "$url" \
        --speedup 4 --pose-every 2 --linger 1 --track "$dir/t$k.txt" --json "$dir/j$k.json" 2>"$dir/s$k.log" &
    fps="$fps $!"
done
for p in $fps; do wait "$p"; done
rc=0
out=$("$check" --radius 0.25 "$dir"/t*.txt 2>&1) || rc=$?
echo "$out" | tail -n 1
ov=$(echo "$out" | sed -n 's/.* \([0-9]*\) overlaps; \([0-9]*\) rediscoveries.*/\1/p')
re=$(echo "$out" | sed -n 's/.* \([0-9]*\) overlaps; \([0-9]*\) rediscoveries.*/\2/p')
if [ "$rc" = 1 ] && [ "${ov:-0}" -gt 0 ] && [ "${re:-0}" -gt 0 ]; then
    echo "PASS: without the fleet the robots' discs overlap ($ov times) and they rediscover ($re) obstacles; fleet_check fails"
    exit 0
fi
echo "FAIL: fleet_check exit $rc, overlaps ${ov:-?}, rediscoveries ${re:-?} (expected a failure with both)"
exit 1
