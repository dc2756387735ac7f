#!/bin/sh
# lcm_loss.sh DAEMON FAKE_SENSOR VP_PLAN COMPARE WORK URL SCENARIO...: packet loss. In a network
# namespace of its own (so that no other test loses packets): `tc qdisc add dev lo root netem loss
# 20%`. Where the kernel has no netem (CONFIG_NET_SCH_NETEM unset: tc says "Specified qdisc kind is
# unknown"), the same loss from the kernel's packet filter: an nftables rule dropping one UDP packet
# in five at random as it arrives on lo (`numgen random mod 5 0 drop`; every receiver of a multicast
# datagram loses it, as with netem on lo). Neither possible (no unshare, ip, tc, or no netem and no
# nft): FAIL, never a test of something else. For each scenario: the sensor resends what got no
# answer and reaches the goal along exactly the trajectory of `vp_plan sim` (a detection applied
# twice would change the map or be rejected), and the daemon rejected nothing. Over all runs: packets
# were dropped (the kernel's counter), detections were sent again, and the daemon answered
# duplicates without applying them (status counter `duplicates`, its exit line).
set -u
if [ "${VP_LOSS_INNER:-}" != 1 ]; then
    for t in unshare ip tc; do
        command -v "$t" >/dev/null 2>&1 || { echo "FAIL: $t not found (tools/setup --lcm installs util-linux, iproute2)"; exit 1; }
    done
    unshare -n true 2>/dev/null || { echo "FAIL: unshare -n: no network namespace of its own for the packet loss"; exit 1; }
    VP_LOSS_INNER=1 exec unshare -n sh -c 'ip link set lo up && ip route add 224.0.0.0/4 dev lo && sh "$0" "$@"' "$0" "$@"
fi
daemon=$1 fake=$2 vpplan=$3 compare=$4 work=$5 url=$6
shift 6
dir=$work/loss
rm -rf "$dir" && mkdir -p "$dir" || exit 1
if tc qdisc add dev lo root netem loss 20% 2>"$dir/tc.err"; then
    loss=netem
    echo "packet loss: tc qdisc add dev lo root netem loss 20% (this test's own namespace)"
    lost() { tc -s qdisc show dev lo | sed -n 's/.*(dropped \([0-9]*\),.*/\1/p' | head -n 1; }
elif command -v nft >/dev/null 2>&1 && nft add table inet vploss 2>"$dir/nft.err" &&
     nft add chain inet vploss in '{ type filter hook prerouting priority 0; policy accept; }' 2>>"$dir/nft.err" &&
     nft add rule inet vploss in iif lo meta l4proto udp numgen random mod 5 0 counter drop 2>>"$dir/nft.err"; then
    loss=nft
    echo "packet loss: no netem in this kernel (tc: $(head -n 1 "$dir/tc.err")); nftables drops 20% of the UDP packets on lo (this test's own namespace)"
    lost() { nft list table inet vploss | sed -n 's/.*counter packets \([0-9]*\) .*/\1/p' | head -n 1; }
else
    echo "FAIL: no packet loss possible here: tc: $(head -n 1 "$dir/tc.err"); nft: $(command -v nft >/dev/null 2>&1 && head -n 1 "$dir/nft.err" || echo 'not found (tools/setup --lcm installs nftables)')"
    exit 1
fi
dpid=""
cleanup() { if [ -n "$dpid" ]; then kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi; }
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
total_resent=0 total_dup=0 runs=0
for run in "$@"; do
  for rep in 1 2 3; do
    scn=$run
    name=$(basename "$scn" .json).$rep
    timeout -k 2 60 "$daemon" --lcm-url "$url" --exit-after 55 --status-hz 20 2>"$dir/$name.daemon.log" &
    dpid=$!
    rc=0
    timeout -k 2 50 "$fake" "$scn" --lcm-url "$url" --timeout 10 --progress \
        --json "$dir/$name.json" 2>"$dir/$name.fake.log" || rc=$?
    kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; dpid=""
    tail -n 1 "$dir/$name.fake.log"
    [ "$rc" = 0 ] || { cat "$dir/$name.fake.log"; echo "FAIL: $name: vp_fake_sensor exited $rc"; exit 1; }
    grep -q COLLISION "$dir/$name.fake.log" && { echo "FAIL: $name: collision"; exit 1; }
    rej=$(sed -n 's/.*exit: [0-9]* handled, \([0-9]*\) rejected.*/\1/p' "$dir/$name.daemon.log")
    [ "$rej" = 0 ] || { grep rejected "$dir/$name.daemon.log" | head; echo "FAIL: $name: the daemon rejected $rej"; exit 1; }
    timeout 30 "$vpplan" sim "$scn" >"$dir/$name.sim.json" 2>/dev/null
    "$compare" "$dir/$name.json" "$dir/$name.sim.json" 1e-6 || { echo "FAIL: $name: not the trajectory of vp_plan sim"; exit 1; }
    r=$(grep -c "sending it again" "$dir/$name.fake.log")
    u=$(sed -n 's/.*, \([0-9]*\) duplicates answered.*/\1/p' "$dir/$name.daemon.log")
    total_resent=$((total_resent + r)) total_dup=$((total_dup + ${u:-0}))
    runs=$((runs + 1))
  done
done
dropped=$(lost)
echo "$runs runs ($loss): packets dropped by the kernel: ${dropped:-?}; detections sent again: $total_resent; duplicates answered by the daemon (not applied): $total_dup"
if [ "${dropped:-0}" = 0 ] || [ "$total_resent" = 0 ] || [ "$total_dup" = 0 ]; then
    echo "FAIL: no packet dropped, no detection sent again or no duplicate answered: the test tested nothing"; exit 1
fi
echo "PASS"
