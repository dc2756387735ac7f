#!/bin/sh
# svg_cover.sh: the SVG draws each obstacle's true shape once and the circles of its cover.
# Usage: svg_cover.sh VP_PLAN WORK NAME plan|sim SCENARIO SHAPES DETECTED COVER [vp_plan options...]
#   SHAPES: elements expected in the "obstacles" layer (the scenario's known shapes: a wall or a circle
#   or a convex polygon one each, a non-convex polygon its convex pieces); DETECTED (sim): the true
#   shapes expected in the "detected" layer (its dashed circles, one per detection, not counted).
#   COVER (plan): "generators": the "cover" layer holds exactly the planner's generators (the JSON's
#   "generators", the cover model of power mode), or a number: that many cover circles (voronoi mode:
#   one circumscribed circle per obstacle; the generators are the merged circles).
# plan: the "inflated" layer holds exactly the planner's generators; sim: "cover" holds as many circles
# as "inflated" (the planner's generators after the run), and more than 0.
set -u
vpplan=$1 work=$2 name=$3 mode=$4 scn=$5 shapes=$6 detected=$7 want_cover=$8
shift 8
svg=$work/$name.svg
out=$("$vpplan" "$mode" "$scn" --svg "$svg" "$@") || { echo "FAIL: vp_plan $mode exited $?"; exit 1; }
# the elements of one layer (<g id="L" ...> up to its </g>; layers do not nest)
count() {
    awk -v id="$1" -v skip="${2:-}" '
        index($0, "<g id=\"" id "\"") == 1 { inside = 1; next }
        inside && index($0, "</g>") == 1 { inside = 0 }
        inside && /^<(circle|polygon|path|rect) / && (skip == "" || index($0, skip) == 0) { n++ }
        END { print n + 0 }' "$svg"
}
obst=$(count obstacles)
cover=$(count cover)
infl=$(count inflated)
echo "$name: obstacles layer $obst shapes, cover layer $cover circles, inflated layer $infl circles"
[ "$obst" = "$shapes" ] || { echo "FAIL: $obst shapes in the obstacles layer, expected $shapes"; exit 1; }
if [ "$mode" = plan ]; then
    gens=$(echo "$out" | sed -n 's/.*"generators":\([0-9]*\).*/\1/p')
    echo "$name: the planner's generators: $gens"
    [ "$want_cover" = generators ] && want_cover=$gens
    [ -n "$gens" ] && [ "$cover" = "$want_cover" ] && [ "$infl" = "$gens" ] ||
        { echo "FAIL: cover $cover (expected $want_cover) and inflated $infl circles, the planner has $gens generators"; exit 1; }
else
    det=$(count detected 'stroke-dasharray="2 3"')
    echo "$name: detected layer $det true shapes"
    [ "$det" = "$detected" ] || { echo "FAIL: $det detected shapes, expected $detected"; exit 1; }
    [ "$cover" -gt 0 ] && [ "$cover" = "$infl" ] || { echo "FAIL: cover $cover circles, inflated $infl"; exit 1; }
fi
echo PASS
