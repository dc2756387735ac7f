#!/bin/sh
# lcm_bigmap.sh DAEMON BIGMAP WORK URL ROUNDS [DAEMON_ARG...]: a daemon (default receive buffer
# option, or the arguments given), then lcm_bigmap against it. The daemon is killed on every exit path.
set -u
daemon=$1 bigmap=$2 work=$3 url=$4 rounds=$5
shift 5
mkdir -p "$work" || exit 1
dpid=""
cleanup() { if [ -n "$dpid" ]; then kill "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi; }
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
timeout -k 2 170 "$daemon" --lcm-url "$url" --exit-after 165 --status-hz 20 "$@" 2>"$work/bigmap_daemon.log" &
dpid=$!
rc=0
timeout -k 2 160 "$bigmap" "$url" "$rounds" || rc=$?
grep -E "listening|map [0-9]+:" "$work/bigmap_daemon.log" | head -n 4
if ! kill -0 "$dpid" 2>/dev/null; then echo "FAIL: vp_daemon died"; exit 1; fi
# The daemon asks for recv_buf_size=4194304; the kernel caps it at net.core.rmem_max (212992 on a stock
# kernel), and LCM then warns. With such a buffer a 12000-obstacle map is lost in about one run in two:
# passing by luck would say nothing, so fail with the cause (docs/lcm-protocol.md).
if [ "$rounds" != 0 ] && grep -q "is smaller than reqested" "$work/bigmap_daemon.log"; then
    grep -A1 "receive buffer size" "$work/bigmap_daemon.log" | head -n 2
    echo "FAIL: the kernel capped the daemon's UDP receive buffer below the 4194304 bytes asked: raise it" \
        "(sysctl -w net.core.rmem_max=4194304); this host loses 12000-obstacle maps"
    exit 1
fi
exit "$rc"
