#!/usr/bin/env bash
# Downloads the official YCB "google_16k" scans and lays them out as grasp::sim::YcbManifest
# expects (docs/objects.md, "The official YCB download"):
#
#   OUT_DIR/manifest.tsv                 one line per object (mass from the project's table)
#   OUT_DIR/<id>/textured.obj|.mtl|texture_map.png
#
# The manifest lists no convex collision parts: the loader decomposes each visual mesh once
# (Bullet HACD) and caches the parts. Masses come from assets/objects/stand_ins.tsv (the published
# YCB masses of the 42 test objects); other ids get "-" and the loader uses enclosed volume x the
# material density (assets/objects/materials.yaml).
#
# Usage: assets/download_ycb.sh [-u BASE_URL] [-m MASS_TSV] -o OUT_DIR [ID ...]
#   -u BASE_URL  where <id>_google_16k.tgz are fetched from (http://, https:// or file://);
#                default: the YCB benchmark site's URL pattern (below). It is not reachable from
#                every machine (not from the project's build machines, for one): use a mirror.
#   -m MASS_TSV  table with columns id and mass_kg (default: stand_ins.tsv beside this script)
#   -o OUT_DIR   the YCB directory to fill (then: GRASP_YCB_DIR=OUT_DIR)
#   ID ...       YCB ids, e.g. 025_mug; default: the 42 test objects (objects/test_set.yaml)
# Objects already in OUT_DIR are not downloaded again. Exit status: 0 ok, 1 a download or an
# archive failed, 2 bad usage.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
base_url="http://ycb-benchmarks.s3-website-us-east-1.amazonaws.com/data/google"
mass_tsv="$here/objects/stand_ins.tsv"
out_dir=""

usage() { sed -n '13,21p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }
die() { echo "download_ycb: error: $*" >&2; exit 1; }

while getopts "u:m:o:h" opt; do
  case "$opt" in
    u) base_url="${OPTARG%/}" ;;
    m) mass_tsv="$OPTARG" ;;
    o) out_dir="$OPTARG" ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[[ -n "$out_dir" ]] || { echo "download_ycb: error: -o OUT_DIR is required" >&2; usage; }
[[ -r "$mass_tsv" ]] || { echo "download_ycb: error: mass table $mass_tsv not readable" >&2; exit 2; }
ids=("$@")
if [[ ${#ids[@]} -eq 0 ]]; then
  mapfile -t ids < <(sed -n 's/^ *- id: *\([0-9A-Za-z_-]*\).*/\1/p' "$here/objects/test_set.yaml")
fi
for id in "${ids[@]}"; do
  [[ "$id" =~ ^[0-9A-Za-z_-]+$ ]] || { echo "download_ycb: error: bad id '$id'" >&2; exit 2; }
done

mkdir -p "$out_dir"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# mass_kg of an id in the mass table, or "-".
mass_of() {
  awk -F'\t' -v id="$1" '
    /^#/ || NF == 0 { next }
    !header { for (i = 1; i <= NF; ++i) col[$i] = i; header = 1; next }
    $col["id"] == id { print $col["mass_kg"]; found = 1; exit }
    END { if (!found) print "-" }' "$mass_tsv"
}

# "bbox_x bbox_y bbox_z triangles" of an OBJ file (triangles: faces fanned into triangles).
obj_stats() {
  awk '
    $1 == "v" { for (k = 1; k <= 3; ++k) { x = $(k + 1) + 0;
                  if (n == 0 || x < lo[k]) lo[k] = x; if (n == 0 || x > hi[k]) hi[k] = x } ++n }
    $1 == "f" { t += NF - 3 }
    END { if (n == 0 || t == 0) exit 1; printf "%.4f\t%.4f\t%.4f\t%d\n", hi[1] - lo[1], hi[2] - lo[2], hi[3] - lo[3], t }' "$1"
}

fetch() {  # fetch ID: downloads and unpacks into OUT_DIR/ID, prints the archive's sha256
  local id="$1" url="$base_url/${id}_google_16k.tgz" archive="$work/$1.tgz"
  curl -fsSL --retry 2 -o "$archive" "$url" || die "cannot download $url (curl exit $?)"
  mkdir -p "$work/$id"
  tar -xzf "$archive" -C "$work/$id" || die "$url: not a readable .tgz archive"
  local obj
  obj="$(find "$work/$id" -path '*google_16k/textured.obj' -print -quit)"
  [[ -n "$obj" ]] || die "$url: no google_16k/textured.obj in the archive"
  mkdir -p "$out_dir/$id.partial"
  for f in textured.obj textured.mtl texture_map.png; do
    [[ -f "$(dirname "$obj")/$f" ]] && cp "$(dirname "$obj")/$f" "$out_dir/$id.partial/"
  done
  rm -rf "${out_dir:?}/$id"
  mv "$out_dir/$id.partial" "$out_dir/$id"  # an object directory appears whole or not at all
  sha256sum "$archive" | cut -d' ' -f1 > "$out_dir/$id/.source_sha256"
}

manifest="$out_dir/manifest.tsv.partial"
printf 'id\tmass_kg\tbbox_x_m\tbbox_y_m\tbbox_z_m\ttriangles\tvisual_file\tcollision_file\tsource_repo\tsource_commit\n' > "$manifest"
for id in "${ids[@]}"; do
  if [[ -f "$out_dir/$id/textured.obj" ]]; then
    echo "download_ycb: $id: already present" >&2
  else
    echo "download_ycb: $id: fetching $base_url/${id}_google_16k.tgz" >&2
    fetch "$id"
  fi
  stats="$(obj_stats "$out_dir/$id/textured.obj")" || die "$out_dir/$id/textured.obj: no vertices or faces"
  sha="$(cat "$out_dir/$id/.source_sha256" 2>/dev/null || echo -)"
  printf '%s\t%s\t%s\t%s\t\tYCB google_16k %s\tsha256:%s\n' "$id" "$(mass_of "$id")" "$stats" \
    "$id/textured.obj" "$base_url" "$sha" >> "$manifest"
done
mv "$manifest" "$out_dir/manifest.tsv"
echo "download_ycb: wrote $out_dir/manifest.tsv (${#ids[@]} objects); use GRASP_YCB_DIR=$out_dir" >&2
