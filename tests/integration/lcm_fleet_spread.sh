#!/bin/sh
# lcm_fleet_spread.sh DAEMON TOOL WORK URL: vp_daemon --fleet 1 and vp_daemon --fleet 2 on URL, and
# lcm_fleet_spread against both (detections, moves and forgets of each robot reach both maps).
set -u
daemon=$1 tool=$2 work=$3 url=$4
dir=$work/fleet_spread
rm -rf "$dir" && mkdir -p "$dir" || exit 1
"$daemon" --fleet 1 --lcm-url "$url" --status-hz 10 --exit-after 60 2>"$dir/daemon1.log" &
d1=$!
"$daemon" --fleet 2 --lcm-url "$url" --status-hz 10 --exit-after 60 2>"$dir/daemon2.log" &
d2=$!
trap 'kill $d1 $d2 2>/dev/null; wait $d1 $d2 2>/dev/null' EXIT
rc=0
timeout 50 "$tool" "$url" || rc=$?
[ $rc = 0 ] || { for k in 1 2; do echo "daemon $k log:"; tail -n 30 "$dir/daemon$k.log"; done; }
exit $rc
