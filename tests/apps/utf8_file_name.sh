#!/bin/sh
# utf8_file_name.sh VP_PLAN CHECK_PATH WORK SCENARIO — app.json_utf8_file_name: a scenario file whose
# name holds bytes that are not UTF-8 (0xff, and 0xc3 cut short) and that has no "name" field, so that
# its file name becomes the scenario name in the output; then the same name for a file that does not
# exist (the name is quoted in the error message). Both outputs must be valid UTF-8 JSON (check_path
# status checks the bytes) with each bad byte written as \ufffd.
set -u
plan=$1 check=$2 work=$3 scn=$4
bad=$(printf 'map\377x\303') # "map" 0xff "x" 0xc3 (a lead byte without its continuation)
dir="$work/utf8_file_name"
rm -rf "$dir" && mkdir -p "$dir" || exit 1
grep -v '"name"' "$scn" >"$dir/$bad.json" || exit 1
fail() { echo "utf8_file_name: $*" >&2; exit 1; }

"$plan" plan "$dir/$bad.json" >"$dir/ok.out.json"
rc=$?
cat "$dir/ok.out.json"
[ "$rc" = 0 ] || fail "exit $rc, expected 0"
"$check" status "$dir/ok.out.json" ok || fail "not valid UTF-8 JSON with status ok"
grep -q '"scenario":"map\\ufffdx\\ufffd"' "$dir/ok.out.json" || fail 'scenario name is not "map\ufffdx\ufffd"'

"$plan" plan "$dir/missing-$bad.json" >"$dir/missing.out.json" 2>/dev/null
rc=$?
cat "$dir/missing.out.json"
[ "$rc" = 2 ] || fail "missing file: exit $rc, expected 2"
"$check" status "$dir/missing.out.json" invalid || fail "missing file: not valid UTF-8 JSON with status invalid"
grep -q 'missing-map\\ufffdx\\ufffd\.json: cannot open' "$dir/missing.out.json" || fail "missing file: message"
echo "utf8_file_name: ok"
