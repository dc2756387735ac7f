#!/bin/sh
# lcm_fleet_cost.sh DAEMON TOOL WORK URL SIDE [POSES]: vp_daemon --fleet 1 and lcm_fleet_cost against
# it (another robot's pose: the daemon's update + replan per pose, and a full build + plan of the same
# map, printed; every pose applied and answered, checked).
set -u
daemon=$1 tool=$2 work=$3 url=$4
shift 4
dir=$work/fleet_cost
rm -rf "$dir" && mkdir -p "$dir" || exit 1
"$daemon" --fleet 1 --fleet-timeout 5 --lcm-url "$url" --status-hz 10 --quiet --exit-after 120 2>"$dir/daemon.log" &
dpid=$!
trap 'kill $dpid 2>/dev/null; wait $dpid 2>/dev/null' EXIT
rc=0
timeout 110 "$tool" "$url" "$@" || rc=$?
[ $rc = 0 ] || { echo "daemon log:"; tail -n 20 "$dir/daemon.log"; }
exit $rc
