#!/bin/sh
# lcm_log_replay.sh: a run recorded with lcm-logger, replayed with lcm-logplayer into a fresh daemon,
# gives the same paths.
# Usage: lcm_log_replay.sh DAEMON FAKE_SENSOR LOGPATHS WORK SCENARIO URL_RECORD URL_REPLAY
# 1. record: vp_daemon and vp_fake_sensor on URL_RECORD, lcm-logger records every channel there;
# 2. replay: a fresh vp_daemon on URL_REPLAY (its paths renamed VOROPLAN_REPLAY_PATH), the fake
#    sensor not running; lcm-logplayer plays only the input channels (MAP, PLAN_REQUEST, DETECTION,
#    POSE) of the recording there, faster than real time; a second lcm-logger records URL_REPLAY;
# 3. compare (lcm_logpaths): the same input messages arrived, and the paths of both logs are equal
#    one by one (seq, request, map, detection, status, points), bit for bit.
# Every process runs under `timeout` and is killed on every exit path (trap). Without a multicast
# route LCM cannot start: the daemons and loggers exit at once and the test fails within seconds.
set -u
daemon=$1 fake=$2 logpaths=$3 work=$4 scn=$5 url_rec=$6 url_rep=$7
dir=$work/log_replay
rec=$dir/record.lcmlog rep=$dir/replay.lcmlog
inputs='MAP PLAN_REQUEST DETECTION POSE'
rm -rf "$dir" && mkdir -p "$dir" || exit 1

pids=""
cleanup() {
    for p in $pids; do kill "$p" 2>/dev/null; done
    for p in $pids; do wait "$p" 2>/dev/null; done
    pids=""
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
fail() { echo "FAIL: $*"; for f in "$dir"/*.log; do echo "--- $f"; tail -n 5 "$f"; done; exit 1; }
alive() { for p in "$@"; do kill -0 "$p" 2>/dev/null || return 1; done; }
count() { "$logpaths" count "$1" "$2" 2>/dev/null || echo 0; }
# stop PID SIGNAL: the process ends (it flushes its log on SIGINT), then it is no longer tracked
stop() {
    kill -"$2" "$1" 2>/dev/null
    wait "$1" 2>/dev/null
    rest=""
    for p in $pids; do [ "$p" = "$1" ] || rest="$rest $p"; done
    pids=$rest
}
# ready LOG PIDS...: the logger has recorded the daemon's heartbeat (both are up and LCM works)
ready() {
    log=$1
    shift
    i=0
    while [ "$(count "$log" VOROPLAN_STATUS)" -lt 1 ]; do
        alive "$@" || fail "a process exited at start: no LCM on this network (no multicast route?)"
        i=$((i + 1))
        [ "$i" -le 50 ] || fail "no status message recorded within 5 s"
        sleep 0.1
    done
}

t0=$(date +%s.%N)
# ---- 1. record ----------------------------------------------------------------------------------
timeout -k 2 40 "$daemon" --lcm-url "$url_rec" --exit-after 38 --status-hz 20 2>"$dir/daemon_record.log" &
d1=$!
pids="$pids $d1"
timeout -k 2 40 lcm-logger -q -f --flush-interval=50 --lcm-url="$url_rec" "$rec" 2>"$dir/logger_record.log" &
l1=$!
pids="$pids $l1"
ready "$rec" "$d1" "$l1"
# --speedup 20: the robot drives at 20x robot.speed, so the log has real gaps to replay (a few s)
rc=0
timeout -k 2 25 "$fake" "$scn" --lcm-url "$url_rec" --timeout 5 --speedup 20 --json "$dir/record.json" \
    2>"$dir/fake.log" || rc=$?
[ "$rc" = 0 ] || fail "vp_fake_sensor exited $rc (goal not reached)"
alive "$d1" || fail "the recording vp_daemon is not running any more"
sleep 0.3                                   # the last path reaches the logger too
stop "$l1" INT
stop "$d1" TERM
n_rec=$(count "$rec" VOROPLAN_PATH)
n_det=$(count "$rec" VOROPLAN_DETECTION)
echo "recorded: $n_rec paths, $n_det detections, $(count "$rec" VOROPLAN_POSE) poses"
[ "$n_det" -ge 1 ] || fail "the recording has no detection (the scenario has unknown obstacles)"
[ "$n_rec" -ge $((n_det + 1)) ] || fail "$n_rec paths recorded for $n_det detections"
t1=$(date +%s.%N)

# ---- 2. replay into a fresh daemon --------------------------------------------------------------
timeout -k 2 30 "$daemon" --lcm-url "$url_rep" --exit-after 28 --status-hz 20 \
    --channel path=VOROPLAN_REPLAY_PATH 2>"$dir/daemon_replay.log" &
d2=$!
pids="$pids $d2"
timeout -k 2 30 lcm-logger -q -f --flush-interval=50 --lcm-url="$url_rep" "$rep" 2>"$dir/logger_replay.log" &
l2=$!
pids="$pids $l2"
ready "$rep" "$d2" "$l2"
timeout -k 2 20 lcm-logplayer -s 4 -e '^VOROPLAN_(MAP|PLAN_REQUEST|DETECTION|FORGET|MOVE|POSE)$' --lcm-url="$url_rep" "$rec" \
    >"$dir/logplayer.log" 2>&1 || fail "lcm-logplayer failed"
i=0
while [ "$(count "$rep" VOROPLAN_REPLAY_PATH)" -lt "$n_rec" ]; do
    alive "$d2" "$l2" || fail "the replay vp_daemon or its logger exited"
    i=$((i + 1))
    [ "$i" -le 50 ] || break                # the comparison below says what is missing
    sleep 0.1
done
sleep 0.3                                   # a path too many would show up now
alive "$d2" || fail "the replay vp_daemon is not running any more"
stop "$l2" INT
stop "$d2" TERM
t2=$(date +%s.%N)

# ---- 3. compare ---------------------------------------------------------------------------------
bad=0
for c in $inputs; do
    a=$(count "$rec" "VOROPLAN_$c") b=$(count "$rep" "VOROPLAN_$c")
    if [ "$a" != "$b" ]; then echo "FAIL: VOROPLAN_$c: $a recorded, $b replayed"; bad=1; fi
done
if grep -q ': rejected ' "$dir/daemon_replay.log"; then
    echo "FAIL: the replay daemon rejected messages:"; grep ': rejected ' "$dir/daemon_replay.log" | head -n 5; bad=1
fi
if grep -lE 'runtime error|Sanitizer' "$dir"/*.log; then echo "FAIL: a sanitizer report in the logs above"; bad=1; fi
"$logpaths" compare "$rec" VOROPLAN_PATH "$rep" VOROPLAN_REPLAY_PATH 0 || bad=1
awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN { printf "record %.1f s, replay %.1f s\n", b - a, c - b }'
[ "$bad" = 0 ] || fail "the replay does not reproduce the recorded paths"
echo "PASS"
