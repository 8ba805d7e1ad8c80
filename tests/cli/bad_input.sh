#!/usr/bin/env bash
# Bad input to the `grasp` program (issue 2, docs/acceptance.md): a missing mesh, a malformed
# URDF, an unknown object id, a YCB directory without a manifest and a bad --mesh object (no
# triangles, a NaN vertex, 100 m wide at its --scale, a missing file) must each give exactly one
# error line on stderr naming the file or id, exit status 2, no crash (status < 128), and no
# result on stdout. `grasp --help` and `grasp trial --help` must exit 0. A key that a config file
# does not know (issue 15: every YAML file the program reads, the reproduce config's quick block
# included) is an error of the same kind, naming the file and the key, and so is an object class
# that is not one of the five, naming the file and the object. A malformed integer option (issue
# 31: a negative seed, one that overflows its type, an empty one, trailing junk; --jobs and --shard
# of the stage commands) is one error line naming the command, the option and the text; so is a
# hand mesh that a found package lacks, and one in millimetres without its scale, naming the link
# and the file.
#
# Usage: bash tests/cli/bad_input.sh path/to/grasp   (from the source tree; ctest does this)
# The missing-mesh case copies an object of the mirror in GRASP_YCB_DIR when it is set; without
# it, it builds a minimal object folder (empty collision files) that is just as valid up to the
# missing textured.obj.
set -u

GRASP=${1:?usage: bad_input.sh path/to/grasp}
SOURCE_DIR=$(pwd)
TMP=$(mktemp -d "${TMPDIR:-/tmp}/grasp_bad_input.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
FAILURES=0

fail() { echo "FAIL $CASE: $*"; FAILURES=$((FAILURES + 1)); }

# How the trial command takes a YCB directory: its flag if it has one, else the environment.
if "$GRASP" trial --help 2>/dev/null | grep -q -- '--ycb-dir'; then YCB_BY_FLAG=1; else YCB_BY_FLAG=0; fi

# run_trial YCB_DIR ARGS...: runs `grasp trial ARGS` with YCB_DIR ("" = none) and records
# STATUS, OUT (stdout) and ERR (stderr).
run_trial() {
  local ycb=$1; shift
  local -a cmd=(env -u GRASP_YCB_DIR "$GRASP" trial "$@")
  if [[ -n $ycb && $YCB_BY_FLAG == 1 ]]; then cmd+=(--ycb-dir "$ycb"); fi
  if [[ -n $ycb && $YCB_BY_FLAG == 0 ]]; then cmd=(env GRASP_YCB_DIR="$ycb" "$GRASP" trial "$@"); fi
  "${cmd[@]}" >"$TMP/out" 2>"$TMP/err"
  STATUS=$?
  OUT=$(cat "$TMP/out")
  ERR=$(cat "$TMP/err")
}

# expect_one_error NEEDLE: the last run failed cleanly with one error line containing NEEDLE.
# Other stderr lines (e.g. the loud stand-in notice) are allowed if they are not errors.
expect_one_error() {
  local needle=$1
  if (( STATUS >= 128 )); then fail "crashed: exit status $STATUS (signal $((STATUS - 128)))"; fi
  if (( STATUS != 2 )); then fail "exit status $STATUS, want 2"; fi
  local errors
  errors=$(grep -ci 'error\|terminate\|abort\|exception' <<<"$ERR")
  if (( errors != 1 )); then fail "$errors error lines on stderr, want 1"; fi
  local last
  last=$(tail -n 1 <<<"$ERR")
  [[ $last == "grasp: error: "* ]] || fail "last stderr line is not 'grasp: error: ...'"
  [[ $last == *"$needle"* ]] || fail "error line does not name '$needle'"
  [[ -z $OUT ]] || fail "stdout not empty: $OUT"
  if (( FAILURES == FAILURES_BEFORE )); then echo "ok   $CASE: $last"; else echo "     stderr: $ERR"; fi
}

begin() { CASE=$1; FAILURES_BEFORE=$FAILURES; }

# --- help -------------------------------------------------------------------------------------
begin help
"$GRASP" --help >"$TMP/out" 2>&1; STATUS=$?
(( STATUS == 0 )) || fail "grasp --help: exit status $STATUS"
grep -q trial "$TMP/out" || fail "grasp --help does not list 'trial'"
"$GRASP" trial --help >"$TMP/out" 2>&1; STATUS=$?
(( STATUS == 0 )) || fail "grasp trial --help: exit status $STATUS"
grep -q -- '--object' "$TMP/out" || fail "grasp trial --help does not list --object"
(( FAILURES == FAILURES_BEFORE )) && echo "ok   help: grasp --help and grasp trial --help exit 0"

# --- a missing mesh ---------------------------------------------------------------------------
begin missing_mesh
OBJ=002_master_chef_can
mkdir -p "$TMP/ycb_missing_mesh/$OBJ"
if [[ -n ${GRASP_YCB_DIR:-} && -f $GRASP_YCB_DIR/manifest.tsv && -d $GRASP_YCB_DIR/$OBJ ]]; then
  cp -r "$GRASP_YCB_DIR/$OBJ/." "$TMP/ycb_missing_mesh/$OBJ/"
  { head -n 1 "$GRASP_YCB_DIR/manifest.tsv"; grep "^$OBJ	" "$GRASP_YCB_DIR/manifest.tsv"; } \
    >"$TMP/ycb_missing_mesh/manifest.tsv"
else
  printf 'id\tmass_kg\tbbox_x_m\tbbox_y_m\tbbox_z_m\ttriangles\tvisual_file\tcollision_file\tsource_repo\tsource_commit\n' \
    >"$TMP/ycb_missing_mesh/manifest.tsv"
  printf '%s\t0.414\t0.1025\t0.1024\t0.1402\t16384\t%s/textured.obj\t%s/textured_coacd_0.stl\tnone\tnone\n' \
    "$OBJ" "$OBJ" "$OBJ" >>"$TMP/ycb_missing_mesh/manifest.tsv"
  : >"$TMP/ycb_missing_mesh/$OBJ/textured_coacd_0.stl"
fi
rm -f "$TMP/ycb_missing_mesh/$OBJ/textured.obj"
run_trial "$TMP/ycb_missing_mesh" --object "$OBJ" --seed 1
expect_one_error "textured.obj"

# --- a malformed URDF -------------------------------------------------------------------------
begin malformed_urdf
mkdir -p "$TMP/hand"
sed 's/^urdf:.*/urdf: broken.urdf/' "$SOURCE_DIR/assets/hands/two_finger_adaptive.yaml" >"$TMP/hand/hand.yaml"
# The real URDF cut off in the middle of an element: not well-formed XML.
head -c 1500 "$SOURCE_DIR/assets/hands/two_finger_adaptive.urdf" >"$TMP/hand/broken.urdf"
run_trial "" --object 006_mustard_bottle --seed 1 --hand "$TMP/hand/hand.yaml"
expect_one_error "broken.urdf"

# --- a hand mesh behind a package:// URI that no package root holds ---------------------------
begin unresolved_package_uri
sed 's/^urdf:.*/urdf: mesh_palm.urdf/' "$SOURCE_DIR/assets/hands/two_finger_adaptive.yaml" >"$TMP/hand/mesh.yaml"
# The palm's box becomes a mesh of package 'userhand'; the package path has no such package.
sed '0,/<box size="[^"]*"\/>/s//<mesh filename="package:\/\/userhand\/meshes\/palm.stl"\/>/' \
  "$SOURCE_DIR/assets/hands/two_finger_adaptive.urdf" >"$TMP/hand/mesh_palm.urdf"
run_trial "" --object 006_mustard_bottle --seed 1 --hand "$TMP/hand/mesh.yaml" --package-path "$TMP/hand"
expect_one_error "package://userhand/meshes/palm.stl"

# --- a hand mesh in a package that is found, but without the file (issue 31) -------------------
begin missing_file_in_found_package
mkdir -p "$TMP/hand/userhand/meshes"
run_trial "" --object 006_mustard_bottle --seed 1 --hand "$TMP/hand/mesh.yaml" --package-path "$TMP/hand"
expect_one_error "package 'userhand' is found"
[[ $ERR == *"has no file 'meshes/palm.stl'"* && $ERR == *"link 'palm'"* ]] ||
  fail "expected the link and the missing path: $ERR"

# --- a hand mesh in millimetres without its scale (issue 31) ------------------------------------
begin unscaled_millimetre_hand_mesh
# The palm's 200 x 60 x 50 mm box as an STL in millimetres, named without scale="0.001 ...".
{
  echo "solid palm"
  for f in "0 0 0|200 0 0|200 60 0" "0 0 0|200 60 0|0 60 0" "0 0 50|200 60 50|200 0 50" \
    "0 0 50|0 60 50|200 60 50" "0 0 0|0 0 50|200 0 50" "0 0 0|200 0 50|200 0 0" \
    "0 60 0|200 60 0|200 60 50" "0 60 0|200 60 50|0 60 50" "0 0 0|0 60 0|0 60 50" \
    "0 0 0|0 60 50|0 0 50" "200 0 0|200 0 50|200 60 50" "200 0 0|200 60 50|200 60 0"; do
    IFS='|' read -r a b c <<<"$f"
    printf 'facet normal 0 0 0\nouter loop\nvertex %s\nvertex %s\nvertex %s\nendloop\nendfacet\n' "$a" "$b" "$c"
  done
  echo "endsolid palm"
} >"$TMP/hand/userhand/meshes/palm.stl"
run_trial "" --object 006_mustard_bottle --seed 1 --hand "$TMP/hand/mesh.yaml" --package-path "$TMP/hand"
expect_one_error "palm.stl is 200 m across"
[[ $ERR == *"link 'palm'"* && $ERR == *"scale"* ]] || fail "expected the link and the scale: $ERR"

# --- an unknown object id ---------------------------------------------------------------------
begin unknown_object_stand_ins
run_trial "" --object 999_no_such_object --seed 1
expect_one_error "999_no_such_object"
if [[ -n ${GRASP_YCB_DIR:-} && -f $GRASP_YCB_DIR/manifest.tsv ]]; then
  begin unknown_object_ycb
  run_trial "$GRASP_YCB_DIR" --object 999_no_such_object --seed 1
  expect_one_error "999_no_such_object"
else
  echo "skip unknown_object_ycb: GRASP_YCB_DIR is not set"
fi

# --- a YCB directory without a manifest -------------------------------------------------------
begin ycb_without_manifest
mkdir -p "$TMP/ycb_empty"
run_trial "$TMP/ycb_empty" --object 006_mustard_bottle --seed 1
expect_one_error "manifest.tsv"

# --- an object from a mesh file (grasp trial --mesh) -----------------------------------------
# The decomposition cache goes into the scratch folder, not the user's ~/.cache.
export XDG_CACHE_HOME="$TMP/cache"
mkdir -p "$TMP/mesh"
printf 'v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\n' >"$TMP/mesh/no_triangles.obj"
begin mesh_without_triangles
run_trial "" --mesh "$TMP/mesh/no_triangles.obj" --mass 0.2 --seed 1
expect_one_error "no_triangles.obj"

printf 'v 0 0 0\nv 0.1 0 0\nv 0 nan 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n' \
  >"$TMP/mesh/nan.obj"
begin mesh_nan_vertex
run_trial "" --mesh "$TMP/mesh/nan.obj" --mass 0.2 --seed 1
expect_one_error "not finite"

# A 10 cm tetrahedron scaled by 1000: 100 m across.
printf 'v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n' \
  >"$TMP/mesh/tetra.obj"
begin mesh_100_m_wide
run_trial "" --mesh "$TMP/mesh/tetra.obj" --mass 0.2 --scale 1000 --seed 1
expect_one_error "100 m across"

begin mesh_missing
run_trial "" --mesh "$TMP/mesh/no_such_mesh.obj" --mass 0.2 --seed 1
expect_one_error "no_such_mesh.obj"

# --- an unknown key in every YAML file the program reads -------------------------------------
# A copy of assets/ with one key added (before the first line starting with ANCHOR, or at the end
# when ANCHOR is empty); GRASP_ASSETS_DIR points the program at it.
# unknown_key_assets NAME FILE ANCHOR LINE: makes $TMP/NAME/assets and sets KEY_FILE.
unknown_key_assets() {
  local name=$1 file=$2 anchor=$3 line=$4
  rm -rf "$TMP/$name"; mkdir -p "$TMP/$name"
  cp -r "$SOURCE_DIR/assets" "$TMP/$name/assets"
  KEY_FILE="$TMP/$name/assets/$file"
  if [[ -z $anchor ]]; then
    printf '%s\n' "$line" >>"$KEY_FILE"
  else
    awk -v anchor="$anchor" -v line="$line" \
      'index($0, anchor) == 1 && !done { print line; done = 1 } { print }' "$KEY_FILE" \
      >"$KEY_FILE.new" && mv "$KEY_FILE.new" "$KEY_FILE"
  fi
}

# run_grasp ARGS...: `grasp ARGS` without a YCB mirror, recording STATUS, OUT and ERR.
run_grasp() {
  env -u GRASP_YCB_DIR "$@" >"$TMP/out" 2>"$TMP/err"
  STATUS=$?
  OUT=$(cat "$TMP/out")
  ERR=$(cat "$TMP/err")
}

# file|anchor|line with the unknown key|its dotted path|how the program reads the file
while IFS='|' read -r file anchor line key how; do
  [[ -z $file ]] && continue
  begin "unknown_key ${file} ${key}"
  unknown_key_assets unknown_key "$file" "$anchor" "$line"
  copy="$TMP/unknown_key/assets"
  case $how in
    trial) run_grasp env GRASP_ASSETS_DIR="$copy" "$GRASP" trial --object 006_mustard_bottle --seed 1 ;;
    trial-flags) run_grasp "$GRASP" trial --object box --seed 1 --config "$copy/configs/sim.yaml" \
      --camera "$copy/configs/camera.yaml" --scene "$copy/configs/scene.yaml" \
      --hand "$copy/hands/two_finger_adaptive.yaml" ;;
    reproduce) run_grasp env GRASP_ASSETS_DIR="$copy" "$GRASP" reproduce --out "$TMP/unknown_key/out" ;;
    reproduce-quick) run_grasp "$GRASP" reproduce --quick --config "$copy/configs/reproduce.yaml" \
      --out "$TMP/unknown_key/out" ;;
  esac
  expect_one_error "$file: unknown key '$key'"
done <<'CASES'
configs/sim.yaml||gravity_vector: [0, 0, -9.81]|gravity_vector|trial-flags
configs/sim.yaml|  time_step_s:|  time_stepp_s: 0.002|physics.time_stepp_s|trial-flags
configs/camera.yaml|    fy: 525|    skew: 0.0|depth_camera.intrinsics.skew|trial-flags
configs/scene.yaml|  x_range_m:|  z_range_m: 0.1|placement.z_range_m|trial-flags
hands/two_finger_adaptive.yaml||thumbs: 2|thumbs|trial-flags
hands/two_finger_adaptive.yaml|  closing_speed_rad_s:|  closing_sped_rad_s: 1|actuator.closing_sped_rad_s|trial-flags
hands/two_finger_adaptive.yaml|    link: finger_0_distal|    colour: red|pads[0].colour|trial-flags
configs/decomposition.yaml|  grid_cells:|  grid_size: 8|decomposition.grid_size|trial
objects/materials.yaml||units: si|units|trial
objects/test_set.yaml|    use: true|    weight_kg: 0.4|objects[0].weight_kg|reproduce
objects/training_set.yaml|  count: 40|  seed: 1|procedural.seed|reproduce
configs/reproduce.yaml|  stable_threshold:|  treshold: 0.6|adaption.treshold|reproduce
configs/reproduce.yaml|    seeds: 1|    sedes: 1|quick.test.sedes|reproduce
configs/reproduce.yaml|quick:|report: true|report|reproduce-quick
CASES

# --- a malformed integer option (issue 31): every one goes through one parser ---------------
# A negative, an overflowing and an empty seed ran as seed 18446744073709551615 (or 0) before.
begin seed_negative
run_trial "" --object box --seed -1
expect_one_error "grasp trial: --seed: '-1' is not a non-negative integer"
begin seed_overflow
run_trial "" --object box --seed 99999999999999999999
expect_one_error "grasp trial: --seed: '99999999999999999999' is out of range (at most 18446744073709551615)"
begin seed_empty
run_trial "" --object box --seed ""
expect_one_error "grasp trial: --seed: '' is not a non-negative integer"
begin seed_trailing_junk
run_trial "" --object box --seed 12abc
expect_one_error "grasp trial: --seed: '12abc' is not a non-negative integer"
# Other commands' integer options: nothing is run or written.
begin reproduce_jobs_junk
run_grasp "$GRASP" reproduce --jobs 2x --out "$TMP/jobs_out"
expect_one_error "grasp reproduce: --jobs: '2x' is not a non-negative integer"
[[ ! -e $TMP/jobs_out ]] || fail "grasp reproduce --jobs 2x made its --out folder"
begin explore_shard_overflow
run_grasp "$GRASP" explore --shard 0/99999999999 --out "$TMP/shard_out"
expect_one_error "grasp explore: --shard '0/99999999999': N: '99999999999' is out of range (at most 2147483647)"

# --- an object class that is not one of the five (object_set.h) -------------------------------
begin unknown_object_class
rm -rf "$TMP/bad_class"; mkdir -p "$TMP/bad_class"
cp -r "$SOURCE_DIR/assets" "$TMP/bad_class/assets"
sed -i '0,/^    class: cylinder$/s//    class: can/' "$TMP/bad_class/assets/objects/test_set.yaml"
run_grasp env GRASP_ASSETS_DIR="$TMP/bad_class/assets" "$GRASP" reproduce --out "$TMP/bad_class/out"
expect_one_error "objects/test_set.yaml: field 'objects[0].class' of object '002_master_chef_can': unknown object class 'can'"

if (( FAILURES > 0 )); then
  echo "$FAILURES check(s) failed (ycb dir passed by $([[ $YCB_BY_FLAG == 1 ]] && echo --ycb-dir || echo GRASP_YCB_DIR))"
  exit 1
fi
echo "all bad-input checks passed"
