#!/usr/bin/env bash
# `grasp trial --mesh FILE --mass KG [--scale S]` (issue 11): an object in no manifest is loaded
# from its mesh file, decomposed into convex parts once (the second run hits the cache) and
# grasped; its line names it "mesh_<file stem>" with "objects": "mesh". --mesh and --object
# exclude each other (exit status 2).
#
# Usage: bash tests/cli/mesh_trial.sh path/to/grasp   (ctest does this)
set -u

GRASP=${1:?usage: mesh_trial.sh path/to/grasp}
TMP=$(mktemp -d "${TMPDIR:-/tmp}/grasp_mesh_trial.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
export XDG_CACHE_HOME="$TMP/cache"  # the decomposition cache, kept out of ~/.cache
FAILURES=0
fail() { echo "FAIL $CASE: $*"; FAILURES=$((FAILURES + 1)); }

# A 50 x 50 x 100 mm block in millimetres (outward-facing triangles).
cat >"$TMP/block.obj" <<'OBJ'
v 0 0 0
v 50 0 0
v 50 50 0
v 0 50 0
v 0 0 100
v 50 0 100
v 50 50 100
v 0 50 100
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 4 8 7
f 4 7 3
f 1 5 8
f 1 8 4
f 2 3 7
f 2 7 6
OBJ

run() {
  env -u GRASP_YCB_DIR "$GRASP" trial "$@" >"$TMP/out" 2>"$TMP/err"
  STATUS=$?
}

CASE=first_run
run --mesh "$TMP/block.obj" --mass 0.2 --scale 0.001 --seed 3
(( STATUS == 0 )) || fail "exit status $STATUS: $(cat "$TMP/err")"
grep -q '"object":"mesh_block"' "$TMP/out" || fail "no \"object\":\"mesh_block\" in $(cat "$TMP/out")"
grep -q '"objects":"mesh"' "$TMP/out" || fail "no \"objects\":\"mesh\""
grep -q 'convex parts (decomposed now, cached), mass 0.2 kg (given)' "$TMP/err" ||
  fail "stderr does not report the decomposition: $(cat "$TMP/err")"
grep -o '"status":"[a-z_]*"' "$TMP/out" >"$TMP/status1"
(( FAILURES == 0 )) && echo "ok   $CASE: $(grep 'convex parts' "$TMP/err")"

CASE=second_run_hits_the_cache_and_pictures_the_grasp
BEFORE=$FAILURES
run --mesh "$TMP/block.obj" --mass 0.2 --scale 0.001 --seed 3 --snapshots "$TMP/snapshots"
(( STATUS == 0 )) || fail "exit status $STATUS"
# The grasp's panel, and its close-up from the hand (GraspScene::RenderCloseUp), both PNG files.
for png in 1_grasp.png 1_grasp_closeup.png sheet.png; do
  head -c 8 "$TMP/snapshots/$png" 2>/dev/null | grep -q PNG || fail "no PNG $TMP/snapshots/$png"
done
grep -q 'convex parts (from the cache)' "$TMP/err" || fail "not from the cache: $(cat "$TMP/err")"
grep -o '"status":"[a-z_]*"' "$TMP/out" >"$TMP/status2"
cmp -s "$TMP/status1" "$TMP/status2" || fail "same seed, another outcome: $(cat "$TMP/status1" "$TMP/status2")"
(( FAILURES == BEFORE )) && echo "ok   $CASE: $(cat "$TMP/status2")"

CASE=mesh_excludes_object
BEFORE=$FAILURES
run --mesh "$TMP/block.obj" --mass 0.2 --object 006_mustard_bottle
(( STATUS == 2 )) || fail "exit status $STATUS, want 2"
(( FAILURES == BEFORE )) && echo "ok   $CASE"

if (( FAILURES > 0 )); then
  echo "$FAILURES check(s) failed"
  exit 1
fi
echo "all mesh trial checks passed"
