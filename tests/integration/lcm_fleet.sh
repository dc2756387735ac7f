#!/bin/sh
# lcm_fleet.sh DAEMON FAKE_SENSOR FLEET_CHECK WORK NAME MODE SCENARIO...: a fleet run, one robot per
# scenario file (robot k = the k-th file, vp_daemon --fleet k and vp_fake_sensor --fleet k).
#
# MODE hosts: every robot is a "host" of its own: a network namespace (a nested `unshare -n`) with
# its own vp_daemon and vp_fake_sensor, joined by a veth pair to a bridge in the test's namespace
# (itself an `unshare -n`), addresses 10.77.0.k/24, multicast routed into the veth (224.0.0.0/4 dev
# eK), LCM URL udpm://239.255.77.1:PORT?ttl=1 (ttl=1: the bridge is one hop, nothing is routed).
# No `ip netns add` (that would write /run/netns outside the test): the veth ends are moved into
# the hosts by pid. All traffic stays inside these namespaces.
# MODE one: all robots in the test's one namespace, on lo (the soak: RSS and backlog).
#
# Then: every sensor exited 0 (goal reached, no collision with an obstacle), fleet_check on the
# tracks (no two discs overlap, no rediscovery, sharing exercised), no daemon rejected anything,
# every daemon applied other robots' poses (its update + replan cost per pose printed), and in
# MODE one: every daemon received every pose the others published (no loss, nothing left queued), no
# replan waited 1 s or more for its path (no backlog), the daemons' VmRSS sampled every 0.5 s flat
# (below).
set -u
if [ "${VP_FLEET_INNER:-}" = host ]; then
    # ---- inside one host: wait for our veth end, configure it, run the robot ----
    k=$1 daemon=$2 fake=$3 dir=$4 url=$5 scn=$6 speedup=$7
    touch "$dir/ns$k" # in our own namespace now: the bridge side may move the veth end in
    i=0
    while ! ip link show "e$k" >/dev/null 2>&1; do
        i=$((i + 1)); [ $i -gt 100 ] && { echo "host $k: no veth e$k" >"$dir/host$k.err"; exit 1; }
        sleep 0.05
    done
    ip link set lo up && ip link set "e$k" up && ip addr add "10.77.0.$k/24" dev "e$k" &&
        ip route add 224.0.0.0/4 dev "e$k" || { echo "host $k: ip setup failed" >"$dir/host$k.err"; exit 1; }
    # wait until every host is up (a file per host), so that no robot starts before the others listen
    touch "$dir/up$k"
    i=0
    while [ "$(ls "$dir"/up* 2>/dev/null | wc -l)" -lt "$VP_FLEET_N" ]; do
        i=$((i + 1)); [ $i -gt 200 ] && break
        sleep 0.05
    done
    ip -o addr show dev "e$k" | awk '{print $4}' >"$dir/addr$k"
    timeout -k 2 100 "$daemon" --fleet "$k" --lcm-url "$url" --quiet --exit-after 95 2>"$dir/d$k.log" &
    dp=$!
    sleep 0.5
    rc=0
    timeout -k 2 90 "$fake" "$scn" --fleet "$k" --lcm-url "$url" --speedup "$speedup" --pose-every 2 --timeout 10 \
        --linger 1.5 --track "$dir/t$k.txt" --json "$dir/j$k.json" 2>"$dir/s$k.log" || rc=$?
    echo $rc >"$dir/rc$k"
    sleep 0.3
    kill "$dp" 2>/dev/null; wait "$dp" 2>/dev/null
    exit 0
fi
if [ "${VP_FLEET_INNER:-}" != bridge ]; then
    VP_FLEET_INNER=bridge exec unshare -n sh "$0" "$@"
fi

# ---- the test's namespace (the bridge) ----
daemon=$1 fake=$2 check=$3 work=$4 name=$5 mode=$6
shift 6
dir=$work/fleet.$name
rm -rf "$dir" && mkdir -p "$dir" || exit 1
n=$#
export VP_FLEET_N=$n
port=$((17900 + $(printf '%s' "$name" | cksum | cut -c1-2)))
url="udpm://239.255.77.1:$port?ttl=1"
speedup=${VP_FLEET_SPEEDUP:-4}
pids=""
cleanup() { for p in $pids; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; }
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
ip link set lo up || { echo "FAIL: ip link set lo up failed (iproute2 missing, or no network namespace)"; exit 1; }
t0=$(date +%s.%N)
if [ "$mode" = hosts ]; then
    if ! ip link add br0 type bridge 2>"$dir/ip.err"; then
        echo "FAIL: no bridge here: $(cat "$dir/ip.err")"; exit 1
    fi
    ip link set br0 type bridge mcast_snooping 0 2>/dev/null
    ip link set br0 up
    k=0
    for scn in "$@"; do
        k=$((k + 1))
        VP_FLEET_INNER=host unshare -n sh "$0" "$k" "$daemon" "$fake" "$dir" "$url" "$scn" "$speedup" &
        hp=$!
        pids="$pids $hp"
        i=0
        while [ ! -f "$dir/ns$k" ]; do
            i=$((i + 1)); [ $i -gt 200 ] && { echo "FAIL: host $k did not start"; exit 1; }
            sleep 0.02
        done
        ip link add "v$k" type veth peer name "e$k" && ip link set "e$k" netns "$hp" &&
            ip link set "v$k" master br0 && ip link set "v$k" up ||
            { echo "FAIL: veth for host $k"; exit 1; }
    done
    wait
    pids=""
    for k in $(seq 1 $n); do
        [ -f "$dir/host$k.err" ] && { cat "$dir/host$k.err"; echo "FAIL: host $k"; exit 1; }
    done
    echo "$n hosts (network namespaces) on a bridge: $(cat "$dir"/addr* | tr '\n' ' ')"
else
    ip route add 224.0.0.0/4 dev lo || { echo "FAIL: no multicast route on lo"; exit 1; }
    url="udpm://239.255.77.1:$port?ttl=0"
    k=0
    dps=""
    for scn in "$@"; do
        k=$((k + 1))
        "$daemon" --fleet "$k" --lcm-url "$url" --quiet --exit-after 165 2>"$dir/d$k.log" &
        dps="$dps $!"
    done
    pids=$dps
    sleep 0.5
    k=0
    fps=""
    for scn in "$@"; do
        k=$((k + 1))
        ( rc=0; timeout -k 2 150 "$fake" "$scn" --fleet "$k" --lcm-url "$url" --speedup "$speedup" --pose-every 2 \
              --timeout 20 --linger 1.5 --track "$dir/t$k.txt" --json "$dir/j$k.json" 2>"$dir/s$k.log" || rc=$?
          echo $rc >"$dir/rc$k" ) &
        fps="$fps $!"
    done
    sleep 3 # maps built, first paths, the fleet moving: the RSS at start
    # every daemon's VmRSS every 0.5 s until the last robot is done (one line per sample)
    ( while [ ! -f "$dir/done" ]; do
          k=0 line=""
          for p in $dps; do k=$((k + 1)); line="$line $(awk '/VmRSS/ {print $2}' "/proc/$p/status" 2>/dev/null || echo 0)"; done
          echo "$line" >>"$dir/rss.samples"
          sleep 0.5
      done ) &
    sampler=$!
    for p in $fps; do wait "$p"; done
    touch "$dir/done"
    wait "$sampler"
    k=0 line=""
    for p in $dps; do k=$((k + 1)); line="$line $(awk '/VmRSS/ {print $2}' "/proc/$p/status" 2>/dev/null || echo 0)"; done
    echo "$line" >>"$dir/rss.samples"
    for p in $dps; do kill "$p" 2>/dev/null; done
    for p in $dps; do wait "$p" 2>/dev/null; done
    pids=""
fi
t1=$(date +%s.%N)
fail=0
tracks=""
for k in $(seq 1 $n); do
    tail -n 2 "$dir/s$k.log" | grep -v '^$'
    rc=$(cat "$dir/rc$k" 2>/dev/null || echo none)
    [ "$rc" = 0 ] || { echo "FAIL: robot $k: vp_fake_sensor exited $rc"; tail -n 5 "$dir/s$k.log"; fail=1; }
    grep -q COLLISION "$dir/s$k.log" && { echo "FAIL: robot $k: collision with an obstacle"; fail=1; }
    line=$(grep 'exit:' "$dir/d$k.log")
    echo "robot $k daemon: ${line#*exit: }"
    rej=$(echo "$line" | sed -n 's/.*exit: [0-9]* handled, \([0-9]*\) rejected.*/\1/p')
    [ "$rej" = 0 ] || { grep -v exit: "$dir/d$k.log" | head -n 5; echo "FAIL: robot $k: its daemon rejected ${rej:-?}"; fail=1; }
    poses=$(echo "$line" | sed -n 's/.* \([0-9]*\) poses (update.*/\1/p')
    [ "${poses:-0}" -gt 0 ] || { echo "FAIL: robot $k: its daemon applied no other robot's pose"; fail=1; }
    tracks="$tracks $dir/t$k.txt"
    sed -n 's/.*, \([0-9]*\) poses published.*/\1/p' "$dir/s$k.log" >"$dir/pub$k"
    echo "$line" | sed -n 's/.* \([0-9]*\) poses received.*/\1/p' >"$dir/recv$k"
done
# MODE one (all daemons up before the first robot moves, stopped after the last one): no message lost
# or left in a queue, each daemon received every pose the other robots published. MODE hosts: each
# host's daemon lives only as long as its own robot, so only the share is printed.
total=0
for k in $(seq 1 $n); do total=$((total + $(cat "$dir/pub$k"))); done
for k in $(seq 1 $n); do
    want=$((total - $(cat "$dir/pub$k"))) got=$(cat "$dir/recv$k")
    if [ "$mode" = one ]; then
        [ "$got" = "$want" ] || { echo "FAIL: robot $k: its daemon received $got of the $want poses the others published"; fail=1; }
    else
        echo "robot $k daemon: received $got of the $want poses the others published (its own lifetime only)"
    fi
done
[ "$mode" = one ] && echo "poses: every daemon received every pose the others published ($total in all: no loss, no backlog left)"
# No backlog during the run either: a daemon handles its messages in the order they arrive, so each
# robot's replan request (one per pose) waits behind every pose queued before it; the longest
# request -> path over the run bounds that daemon's backlog. It must stay under 1 s, the fleet
# timeout (a daemon further behind would take live robots for gone). Seen: up to 120 ms (host preset,
# ctest -j2). Under AddressSanitizer every handler is several times slower and ten daemons on two
# cores fall behind (up to 0.9 s seen): there it is printed, not checked.
asan=0
grep -q -a __asan_init "$daemon" && asan=1
lat_max=0
for k in $(seq 1 $n); do
    l=$(sed -n 's/.*replans (request -> path mean [0-9]* us, max \([0-9]*\) us).*/\1/p' "$dir/s$k.log")
    [ -n "$l" ] || { echo "FAIL: robot $k: no request -> path latency in its log"; fail=1; continue; }
    [ "$l" -gt "$lat_max" ] && lat_max=$l
    if [ "$mode" = one ] && [ $asan = 0 ] && [ "$l" -ge 1000000 ]; then
        echo "FAIL: robot $k: a replan waited $l us for its path (a backlog of at least that)"; fail=1
    fi
done
echo "backlog: the longest request -> path of any robot: $lat_max us$([ $asan = 1 ] && echo ' (AddressSanitizer build: printed, not checked)')"
"$check" --radius 0.25 --min-shared "${VP_FLEET_MIN_SHARED:-1}" $tracks || fail=1
if [ "$mode" = one ]; then
    # Under AddressSanitizer (the asan preset) the RSS is the sanitizer's allocator (its quarantine
    # keeps every freed LCM message buffer for a while): printed, not checked; LeakSanitizer checks leaks.
    # Flat: from the first sample (3 s in) to the last (after the last robot), growing by less than
    # 256 kB in all and by less than 128 kB over the second half of the samples (about 2600 poses per
    # daemon: a leak of 100 bytes a pose would show). Quiet runs grow by 0-20 kB; with the 2 cores
    # loaded by other work (two fuzzers, session 8) the daemons fell behind, their LCM queues grew, and
    # the heap's high-water mark rose in steps: 64-76 kB in the second half, 128-136 kB in all, then
    # flat, on main too (the limits were 64 and 128 kB then, and failed there). LeakSanitizer (the asan
    # preset) checks for memory that is lost.
    ns=$(wc -l <"$dir/rss.samples")
    for k in $(seq 1 $n); do
        col=$(awk -v k="$k" '{print $k}' "$dir/rss.samples")
        a=$(echo "$col" | head -n 1) b=$(echo "$col" | tail -n 1)
        mid=$(echo "$col" | sed -n "$(( (ns + 1) / 2 ))p") hi=$(echo "$col" | sort -n | tail -n 1)
        hi2=$(echo "$col" | tail -n $(( ns - (ns + 1) / 2 + 1 )) | sort -n | tail -n 1)
        echo "robot $k daemon VmRSS ($ns samples, 0.5 s apart): $a kB at start, $mid kB half way, $b kB at the end, $hi kB at most"
        if [ $asan = 0 ]; then
            [ $((b - a)) -lt 256 ] || { echo "FAIL: robot $k: the daemon's RSS grew by $((b - a)) kB"; fail=1; }
            [ $((hi2 - mid)) -lt 128 ] || { echo "FAIL: robot $k: the daemon's RSS grew by $((hi2 - mid)) kB in the second half"; fail=1; }
        fi
    done
    [ "$ns" -ge 4 ] || { echo "FAIL: only $ns RSS samples"; fail=1; }
    [ $asan = 1 ] && echo "note: an AddressSanitizer build: the RSS is printed, not checked"
fi
echo "fleet $name: $n robots ($mode), $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }') s wall"
[ $fail = 0 ] && echo "PASS" || echo "FAIL"
exit $fail
