#!/bin/sh
# lcm_fleet_hostile.sh DAEMON TOOL WORK URL: vp_daemon --fleet 1 --fleet-timeout 3 and
# lcm_fleet_hostile against it (bad and good messages on the fleet channels, counters checked).
set -u
daemon=$1 tool=$2 work=$3 url=$4
dir=$work/fleet_hostile
rm -rf "$dir" && mkdir -p "$dir" || exit 1
"$daemon" --fleet 1 --fleet-timeout 3 --lcm-url "$url" --status-hz 10 --exit-after 60 2>"$dir/daemon.log" &
dpid=$!
trap 'kill $dpid 2>/dev/null; wait $dpid 2>/dev/null' EXIT
rc=0
timeout 50 "$tool" "$url" || rc=$?
[ $rc = 0 ] || { echo "daemon log:"; cat "$dir/daemon.log"; }
exit $rc
