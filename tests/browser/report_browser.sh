#!/usr/bin/env bash
# The report in a real browser (issue 20): report.html of a real small run, opened in headless
# Chromium (tests/browser/check_report.py, DevTools protocol), must show no image that fails to
# load, no script error, no broken local link and no figure whose content (a title) runs off its
# edge, and must show one snapshot sheet per trial, each linked from the trials table.
#
# The run: a copy of the shared small run (tests/cli/train_small_run.sh, tests/cli/
# small_reproduce.yaml) resumed by `grasp reproduce --snapshots all` on one shard of its test
# trials (they are done, so it only replays them for their sheets, and each replay must equal the
# trial's line), then `grasp summarize` and experiments/report/make_report.py on its
# trials.jsonl: the producer's own tools, as a user running the shards would.
#
# First a control page proves that the checker finds what it is there to find: an image that
# does not exist, a script that throws, and Fig. 4 as it was drawn before its title was fitted
# (the title runs off the right edge). The check must fail on it, naming all three. And
# make_report.py's own guard must refuse to save that figure, while its fit_title makes it fit.
#
# Usage: bash tests/browser/report_browser.sh path/to/grasp path/to/small_run   (from the source
# tree; ctest does this, after its fixture small_run). Skipped (exit 77) only when Chromium is
# not installed (Debian: chromium; `./dev setup` installs it); CHROMIUM names another
# executable. Uses GRASP_YCB_DIR when set, else stand-ins (as the small run does).
set -u
# shellcheck source=../cli/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/../cli/lib.sh" "$@"
CHROMIUM=${CHROMIUM:-$(command -v chromium || true)}
if [ -z "$CHROMIUM" ] || [ ! -x "$CHROMIUM" ]; then
  echo "chromium is not installed (Debian: chromium; ./dev setup installs it): skipping"
  exit 77
fi
make_tmp report_browser

python=""
for candidate in ${GRASP_PYTHON:-} python3 /usr/bin/python3; do
  if "$candidate" -c 'import matplotlib' >/dev/null 2>&1; then python=$candidate; break; fi
done
[ -n "$python" ] || { fail "no python3 with matplotlib (Debian: python3-matplotlib)"; exit 1; }
check() { "$python" "$SOURCE_DIR/tests/browser/check_report.py" --chromium "$CHROMIUM" "$@"; }

# 1. The control page.
mkdir -p "$TMP/control"
"$python" - "$TMP/control/fig4_old.png" <<'EOF' || fail "drawing the control figure failed"
# Fig. 4 as make_report.py drew it before the fix: the title is wider than the figure.
import sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, ax = plt.subplots(figsize=(5, 3.2))
ax.bar(range(4), [9, 3, 2, 1], color="#4477aa")
ax.set_xlabel("adaption iterations (executed actions)")
ax.set_ylabel("trials")
ax.set_title("Fig. 4: iterations needed (predicted-unstable initial grasps)")
ax.set_xticks(range(4))
fig.tight_layout()
fig.savefig(sys.argv[1], dpi=100)
EOF
cat >"$TMP/control/index.html" <<'EOF'
<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>control</title></head><body>
<div class=figs><img src='fig4_old.png' alt='old Fig. 4'><img src='missing.png' alt='missing'></div>
<script>drawFigure();</script>
</body></html>
EOF
check --root "$TMP/control" --page index.html >"$TMP/control.out" 2>&1
status=$?
(( status == 1 )) || fail "control page: check status $status, want 1"
for problem in "image did not load: missing.png" "script error: ReferenceError: drawFigure" \
               "figure cut off: fig4_old.png"; do
  grep -qF -- "$problem" "$TMP/control.out" || fail "control page: the check missed '$problem'"
done
(( FAILURES == 0 )) && echo "ok   control page: the check finds the missing image, the script error and the cut-off title"
(( FAILURES == 0 )) || cat "$TMP/control.out"

# make_report.py's own guard: save() refuses that figure, and fit_title() makes it fit.
"$python" - "$SOURCE_DIR/experiments/report" "$TMP/control" >"$TMP/guard.out" 2>&1 <<'EOF'
import os, sys
sys.path.insert(0, sys.argv[1])
import make_report
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
title = "Fig. 4: iterations needed (predicted-unstable initial grasps)"
fig, ax = plt.subplots(figsize=(5, 3.2))
ax.set_title(title)
fig.tight_layout()
try:
    make_report.save(fig, os.path.join(sys.argv[2], "refused.png"))
    sys.exit("save() wrote a figure whose title runs off its edge")
except make_report.LayoutError as e:
    print(f"refused: {e}")
fig, ax = plt.subplots(figsize=(5, 3.2))
make_report.fit_title(fig, ax, title)
make_report.save(fig, os.path.join(sys.argv[2], "fitted.png"))
print(f"fitted: {ax.get_title()!r}")
EOF
if grep -qF "refused: refused.png: content does not fit the 500 x 320 px figure: 'Fig. 4" "$TMP/guard.out" &&
   grep -q "^fitted: " "$TMP/guard.out"; then
  echo "ok   make_report.py refuses the cut-off title at save time, and fit_title makes it fit"
else
  fail "make_report.py's layout guard:"$'\n'"$(cat "$TMP/guard.out")"
fi

# 2. The report of a real small run: the shared one's trials of shard 0/14, with their sheets.
run=$TMP/run
copy_small_run "$run"
rm -rf "$run/summary.json" "$run/report"  # the whole run's, made again below for the shard
"$GRASP" reproduce --config "$SMALL_CONFIG" --shard 0/14 --snapshots all --jobs "$(nproc)" \
  --progress none --out "$run" >"$TMP/run.out" 2>"$TMP/run.err" ||
  { fail "grasp reproduce failed:"; cat "$TMP/run.err"; exit 1; }
# The sheets are replays: they must show the trials the small run counted.
replays=$(sed -n 's/.*; \([0-9]*\) of \([0-9]*\) replays identical to trials.jsonl$/\1 \2/p' "$TMP/run.err")
if [ -n "$replays" ] && [ "${replays% *}" = "${replays#* }" ]; then
  echo "ok   the snapshot replays are the small run's trials (${replays% *} of ${replays#* } identical)"
else
  fail "the snapshot replays differ from the trials (${replays:-no count}):"; cat "$TMP/run.err"
fi
"$GRASP" summarize "$run/trials.jsonl" --out "$run/summary.json" >/dev/null 2>"$TMP/summarize.err" ||
  { fail "grasp summarize failed:"; cat "$TMP/summarize.err"; exit 1; }
"$python" "$SOURCE_DIR/experiments/report/make_report.py" --summary "$run/summary.json" \
  --out-dir "$run/report" 2>"$TMP/report.err" ||
  { fail "make_report.py failed:"; cat "$TMP/report.err"; exit 1; }
trials=$(wc -l <"$run/trials.jsonl")
sheets=$(ls "$run"/snapshots/*/sheet.png 2>/dev/null | wc -l)
(( trials >= 2 && sheets == trials )) ||
  fail "the run has $trials trials and $sheets sheets, want >= 2 trials with a sheet each"
check --root "$run" --page report/report.html --sheets "$trials" >"$TMP/report.out" 2>&1
status=$?
cat "$TMP/report.out"
(( status == 0 )) && echo "ok   report.html: every image loads, no script error, no figure cut off, $trials sheets linked" ||
  fail "report.html: check status $status, want 0"

finish "browser checks"
