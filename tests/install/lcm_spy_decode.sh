#!/bin/sh
# lcm_spy_decode.sh DAEMON LOGGER PYDIR SRC WORK URL JAR — integration.lcm_spy_decode: what lcm-spy
# would show. lcm-logger records a real exchange (vp_daemon, apps/python/vp_client.py on
# default.json: map, plan request, roadmap, path, heartbeats); tools/lcm-spy --decode decodes every
# event of the log with lcm-spy's own type database and the type jar of this build; each VOROPLAN_*
# channel of the exchange must be there with its type. Needs the private namespace (tools/test).
set -u
daemon=$1 logger=$2 pydir=$3 src=$4 work=$5 url=$6 jar=$7
dir=$work/lcm_spy_decode
rm -rf "$dir" && mkdir -p "$dir" || exit 1
dpid="" lpid=""
cleanup() {
    for p in $dpid $lpid; do kill "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
fail() { echo "FAIL: $*"; exit 1; }

timeout -k 2 60 "$logger" --lcm-url="$url" -f "$dir/exchange.lcmlog" -q 2>"$dir/logger.log" &
lpid=$!
timeout -k 2 60 "$daemon" --lcm-url "$url" --exit-after 55 --quiet 2>"$dir/daemon.log" &
dpid=$!
PYTHONPATH=$pydir timeout -k 2 30 python3 "$src/apps/python/vp_client.py" "$src/tests/data/default.json" \
    --lcm-url "$url" --timeout 10 >"$dir/client.out" 2>&1 || { cat "$dir/client.out"; fail "vp_client.py"; }
sleep 0.5 # the heartbeat after the path
kill -INT "$lpid"; wait "$lpid" 2>/dev/null; lpid=""
[ -s "$dir/exchange.lcmlog" ] || fail "lcm-logger wrote nothing"
rc=0
VP_LCM_TYPES_JAR=$jar sh "$src/tools/lcm-spy" --decode "$dir/exchange.lcmlog" >"$dir/decode.out" 2>&1 || rc=$?
cat "$dir/decode.out"
[ "$rc" = 0 ] || fail "tools/lcm-spy --decode exited $rc"
for ct in MAP:map_t PLAN_REQUEST:plan_request_t ROADMAP:roadmap_t PATH:path_t STATUS:status_t; do
    grep -q "^VOROPLAN_${ct%%:*} voroplan\.${ct##*:} x[0-9]" "$dir/decode.out" ||
        fail "VOROPLAN_${ct%%:*} not decoded as voroplan.${ct##*:}"
done
echo "PASS"
