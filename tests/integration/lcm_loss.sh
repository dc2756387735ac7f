#!/bin/sh
# lcm_loss.sh DAEMON FAKE_SENSOR VP_PLAN COMPARE WORK URL SCENARIO...: packet loss. In a network
# namespace of its own (so that no other test loses packets), `tc qdisc add dev lo root netem loss
# 20%`; where the kernel has no netem (sch_netem), the exact error is printed and the fake sensor's
# in-process --drop 0.2 is used instead (it drops a fifth of the map, request and detection messages
# it sends and of the paths it receives). For each scenario: the sensor resends what got no answer,
# reaches the goal along exactly the trajectory of `vp_plan sim` (a detection applied twice would
# change the map or be rejected), and the daemon rejected nothing.
set -u
if [ "${VP_LOSS_INNER:-}" != 1 ]; then
    if unshare -n true 2>/dev/null; then
        VP_LOSS_INNER=1 exec unshare -n sh -c 'ip link set lo up && ip route add 224.0.0.0/4 dev lo && sh "$0" "$@"' "$0" "$@"
    fi
    echo "note: no namespace of its own (unshare -n failed): netem is not tried, --drop is used"
    VP_LOSS_NO_NETEM=1
fi
daemon=$1 fake=$2 vpplan=$3 compare=$4 work=$5 url=$6
shift 6
dir=$work/loss
rm -rf "$dir" && mkdir -p "$dir" || exit 1
drop=""
if [ "${VP_LOSS_NO_NETEM:-}" != 1 ] && tc qdisc add dev lo root netem loss 20% 2>"$dir/tc.err"; then
    echo "packet loss: netem loss 20% on lo (this test's own namespace)"
else
    echo "packet loss: netem unavailable here ($(cat "$dir/tc.err" 2>/dev/null | head -n 1)); using vp_fake_sensor --drop 0.2"
    drop="--drop 0.2"
fi
dpid=""
cleanup() { if [ -n "$dpid" ]; then kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi; }
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
total_dropped=0 total_resent=0 total_dup=0 runs=0
for run in "$@"; do
  for seed in 3 4 5; do
    scn=$run
    name=$(basename "$scn" .json).$seed
    timeout -k 2 60 "$daemon" --lcm-url "$url" --exit-after 55 --status-hz 20 2>"$dir/$name.daemon.log" &
    dpid=$!
    rc=0
    timeout -k 2 50 "$fake" "$scn" --lcm-url "$url" --timeout 10 --progress $drop --drop-seed $seed \
        --json "$dir/$name.json" 2>"$dir/$name.fake.log" || rc=$?
    kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; dpid=""
    tail -n 1 "$dir/$name.fake.log"
    [ "$rc" = 0 ] || { cat "$dir/$name.fake.log"; echo "FAIL: $name: vp_fake_sensor exited $rc"; exit 1; }
    grep -q COLLISION "$dir/$name.fake.log" && { echo "FAIL: $name: collision"; exit 1; }
    rej=$(sed -n 's/.*exit: [0-9]* handled, \([0-9]*\) rejected.*/\1/p' "$dir/$name.daemon.log")
    [ "$rej" = 0 ] || { grep rejected "$dir/$name.daemon.log" | head; echo "FAIL: $name: the daemon rejected $rej"; exit 1; }
    timeout 30 "$vpplan" sim "$scn" >"$dir/$name.sim.json" 2>/dev/null
    "$compare" "$dir/$name.json" "$dir/$name.sim.json" 1e-6 || { echo "FAIL: $name: not the trajectory of vp_plan sim"; exit 1; }
    d=$(sed -n 's/.*, \([0-9]*\) message(s) dropped.*/\1/p' "$dir/$name.fake.log")
    r=$(grep -c "sending it again" "$dir/$name.fake.log")
    u=$(sed -n 's/.*, \([0-9]*\) duplicates answered.*/\1/p' "$dir/$name.daemon.log")
    total_dropped=$((total_dropped + ${d:-0})) total_resent=$((total_resent + r)) total_dup=$((total_dup + ${u:-0}))
    runs=$((runs + 1))
  done
done
echo "$runs runs: messages dropped by --drop: $total_dropped; detections sent again: $total_resent; duplicates answered by the daemon (not applied): $total_dup"
if [ -n "$drop" ] && { [ "$total_resent" = 0 ] || [ "$total_dup" = 0 ]; }; then
    echo "FAIL: no detection was sent again or no duplicate answered: the test tested nothing"; exit 1
fi
echo "PASS"
