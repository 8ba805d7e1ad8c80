#!/usr/bin/env bash
# The areas of experiments/src depend one way (experiments/CMakeLists.txt, docs/architecture.md):
# every #include "<area>/..." of a file in experiments/src/<area>/ must name its own area or one
# it may use. Prints each include that breaks the rule and exits 1; 0 when there is none.
#
# Usage: bash tests/lint/experiment_areas.sh   (from the source tree; ctest does this)
set -u
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 1

declare -A allowed=(
  [batch]="batch"
  [records]="records"
  [trials]="trials records batch"
  [summary]="summary records batch"
  [pipeline]="pipeline trials records batch"
  [cli]="cli pipeline summary trials records batch"
)
status=0
for dir in experiments/src/*/; do
  area=$(basename "$dir")
  if [ -z "${allowed[$area]+set}" ]; then
    echo "experiments/src/$area: an area this check does not know (add it to its table)"
    status=1
    continue
  fi
  while IFS=: read -r file line text; do
    used=$(sed -E 's/.*#include "([a-z_]+)\/.*/\1/' <<<"$text")
    [ -n "${allowed[$used]+set}" ] || continue  # grasp/, grasp_sim/: the libraries
    if ! grep -qw "$used" <<<"${allowed[$area]}"; then
      echo "$file:$line: $area may not include $used/ ($text)"
      status=1
    fi
  done < <(grep -n '#include "[a-z_]*/' "$dir"*.h "$dir"*.cc 2>/dev/null)
done
if compgen -G "experiments/src/*.cc" >/dev/null || compgen -G "experiments/src/*.h" >/dev/null; then
  echo "experiments/src: files outside the areas: $(ls experiments/src/*.{cc,h} 2>/dev/null)"
  status=1
fi
[ "$status" -eq 0 ] && echo "experiment areas: every include points one way"
exit "$status"
