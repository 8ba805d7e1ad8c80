#!/usr/bin/env bash
# Does `grasp check-regression` guard the best method row? (issue 28; docs/regression.md, "Does it
# guard the best row?") tests/regression/baseline_default.json holds the guarded counts of the
# default run (base seed 2016, 210 paired trials: `check-regression --update` on its summary).
# Swapping the best row's choice for a random action, i.e. its success for that of its own loop's
# random row (the same loop choosing at random among the same actions), must fail the check;
# the unchanged counts must pass it.
set -euo pipefail
grasp=$1
here=$(dirname "$0")
best=vision+replan          # the best row of the default runs (docs/vision.md, "Results")
random=vision_random+replan # its loop's random row (records/method_row.h, RandomRowOf)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$grasp" check-regression --summary "$here/baseline_default.json" \
  --baseline "$here/baseline_default.json" > "$out/same.txt"
python3 - "$here/baseline_default.json" "$best" "$random" "$out/swapped.json" <<'PY'
import json, sys
baseline, best, random, out = sys.argv[1:]
counts = json.load(open(baseline))
methods = counts["methods"]
print(f"{best}: {methods[best]['total']['stable']}/{methods[best]['total']['n']}, "
      f"swapped for {random}: {methods[random]['total']['stable']}/{methods[random]['total']['n']}")
methods[best] = methods[random]
json.dump(counts, open(out, "w"))
PY
if "$grasp" check-regression --summary "$out/swapped.json" \
     --baseline "$here/baseline_default.json" > "$out/swapped.txt"; then
  cat "$out/swapped.txt"
  echo "FAIL: the best row swapped for a random action passes the regression check"
  exit 1
fi
grep "success of row $best " "$out/swapped.txt"
echo "ok: the best row swapped for a random action fails the regression check"
