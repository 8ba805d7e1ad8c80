#!/usr/bin/env bash
# The Slurm example on a real cluster (issue 20): a one-node Slurm cluster on 127.0.0.1
# (tests/cluster/slurm_cluster.sh: munged, slurmctld and slurmd from Debian's slurm-wlm and
# munge, configured in a temporary folder) runs
#
# 1. an array job of 3 tasks and a job after it (--dependency afterok): the afterok job must
#    start only after the three tasks, see their output, and every job must end COMPLETED;
# 2. experiments/slurm/reproduce_array.sh with 3 shards on the small config of the shell tests
#    (tests/cli/small_reproduce.yaml): its merged trials.jsonl must be byte for byte the one of
#    the one-machine `grasp reproduce` with the same config (the shared small run,
#    tests/cli/train_small_run.sh), and the merge job must have written the summary and the
#    report.
#
# 3. reproduce_array.sh --sweep into the same output folder, on the small config with its sweep
#    narrowed to two objects (the sweep block is left out of the config hash): the training jobs
#    find their work done, the sweep array and its merge job run, and the merged sweep (each
#    level's trials.jsonl and summary.json, and sweep.json) is byte for byte a one-machine `grasp
#    sweep` of the same config. About 20 s; GRASP_CLUSTER_SWEEP=0 leaves it out.
#
# It also prints how often each stage ran, and fails if one ran twice: the exploration and
# experience trials each once, in their array's tasks (every key in exactly one task); the
# prototype and training jobs only merge those logs and learn; the test shards run only the test
# trials.
#
# Usage: bash tests/cluster/reproduce_array.sh path/to/grasp path/to/small_run   (from the source
# tree; ctest does this, after its fixture small_run). Skipped (exit 77) when not root or
# slurm-wlm / munge are not installed (`./dev setup` installs them). Uses GRASP_YCB_DIR when set,
# else the built-in stand-ins (for both runs alike: the small run is made with the same).
set -u
# shellcheck source=../cli/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/../cli/lib.sh" "$@"
# shellcheck source=slurm_cluster.sh
source "$SOURCE_DIR/tests/cluster/slurm_cluster.sh"
if ! why=$(slurm_cluster_check); then
  echo "$why: skipping"
  exit 77
fi

cleanup_hook() { slurm_cluster_stop; }
make_tmp cluster
chmod 0755 "$TMP"  # munged, running as the munge user, reaches its socket and key through it
# Wall time limit of each wait for the queue to drain (the whole test takes a few minutes).
kQueueTimeoutS=1200

# expect_completed MIN: the completion records hold at least MIN jobs (array tasks count one
# each), all COMPLETED with exit code 0:0; sets RECORDED_JOBS to how many.
expect_completed() {
  local min=$1 jobs bad
  jobs=$(slurm_cluster_jobs)
  RECORDED_JOBS=$(grep -c . <<<"$jobs")
  (( RECORDED_JOBS >= min )) || fail "$RECORDED_JOBS finished jobs recorded, want >= $min:"$'\n'"$jobs"
  bad=$(awk '$3 != "COMPLETED" || $4 != "0:0"' <<<"$jobs")
  [ -z "$bad" ] || fail "jobs that did not complete:"$'\n'"$bad"
}

started=$SECONDS
slurm_cluster_start "$TMP/cluster" || { fail "the cluster did not start"; exit 1; }
echo "ok   cluster up ($(sinfo -h -o '%N %c CPUs %T'), SLURM_CONF=$SLURM_CONF) in $((SECONDS - started)) s"

# 1. An array job and an afterok job after it.
mkdir -p "$TMP/smoke"
array=$(sbatch --parsable --job-name smoke-array --array 0-2 --output "$TMP/smoke/task-%a.out" \
  --wrap 'echo "task $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_TASK_COUNT on $SLURMD_NODENAME"; sleep 1') ||
  fail "sbatch of the array job failed"
after=$(sbatch --parsable --job-name smoke-after --dependency "afterok:$array" \
  --output "$TMP/smoke/after.out" --wrap "cat $TMP/smoke/task-*.out") ||
  fail "sbatch of the afterok job failed"
slurm_cluster_wait_idle 60 || fail "the smoke jobs did not finish"
expected=$(printf 'task %d of 3 on node0\n' 0 1 2)
if [ "$(cat "$TMP/smoke/after.out" 2>/dev/null)" = "$expected" ]; then
  echo "ok   array job $array (3 tasks) then afterok job $after: the latter saw all three outputs"
else
  fail "afterok job output is not the three tasks' lines:"$'\n'"$(cat "$TMP/smoke/after.out" 2>&1)"
fi
expect_completed 4
smoke_jobs=$RECORDED_JOBS

# 2. The reproduction: one machine (the shared small run), then 3 shards on the cluster.
python=""
for candidate in ${GRASP_PYTHON:-} python3 /usr/bin/python3; do
  if "$candidate" -c 'import matplotlib' >/dev/null 2>&1; then python=$candidate; break; fi
done
[ -n "$python" ] || fail "no python3 with matplotlib (Debian: python3-matplotlib) for the report"

copy_small_run "$TMP/one"
echo "ok   one-machine grasp reproduce: the shared small run, $(wc -l <"$TMP/one/trials.jsonl") trials"

started=$SECONDS
submitted=$(cd "$SOURCE_DIR" && GRASP_BIN="$GRASP" GRASP_PYTHON="$python" GRASP_CPUS_PER_TASK=1 \
  GRASP_TIME_LIMIT=00:30:00 experiments/slurm/reproduce_array.sh 3 "$TMP/array" \
  --config "$SMALL_CONFIG" 2>&1) || { fail "reproduce_array.sh failed: $submitted"; exit 1; }
echo "ok   $submitted"
slurm_cluster_wait_idle "$kQueueTimeoutS" || fail "the reproduction jobs did not finish"
echo "ok   queue drained in $((SECONDS - started)) s"
# The submit script's jobs (3 exploration tasks, the prototype job, 3 experience tasks, the
# training job, 3 test shards and the merge) must all have completed.
expect_completed $((smoke_jobs + 3 + 1 + 3 + 1 + 3 + 1))
echo "     $((RECORDED_JOBS - smoke_jobs)) reproduction jobs recorded: $(slurm_cluster_jobs | tail -n +$((smoke_jobs + 1)) |
  awk '{printf "%s%s %s %s (%s .. %s)", sep, $1, $2, $3, substr($5, 12), substr($6, 12); sep="; "}')"

if cmp -s "$TMP/one/trials.jsonl" "$TMP/array/trials.jsonl"; then
  echo "ok   merged trials.jsonl of 3 shards identical to the one-machine run's ($(wc -l <"$TMP/one/trials.jsonl") lines)"
else
  fail "merged trials.jsonl differs from the one-machine run's"
  cmp "$TMP/one/trials.jsonl" "$TMP/array/trials.jsonl"
fi
# The merge job's summary is the one a one-machine run writes (summary/build_summary.h), but
# for its accounting (the trials' CPU and wall seconds, which no two runs share).
same_summary() {
  "$python" - "$1" "$2" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for s in (a, b):
    acc = s.pop("accounting")
    for block in [acc["all"]] + list(acc["stages"].values()):
        block.pop("cpu_s"); block.pop("wall_s")
    acc["all"].pop("cpu_s_per_grasp"); acc["all"].pop("real_time_factor")
    s["accounting"] = acc
sys.exit(0 if a == b else 1)
PY
}
if same_summary "$TMP/one/summary.json" "$TMP/array/summary.json"; then
  echo "ok   the merge job's summary.json is the one-machine run's (but for the CPU and wall seconds)"
else
  fail "the merge job's summary.json differs from the one-machine run's"
  diff "$TMP/one/summary.json" "$TMP/array/summary.json" | head -20
fi
for f in summary.json report/report.html report/fig4_iterations.png; do
  [ -s "$TMP/array/$f" ] && echo "ok   merge job wrote $f" || fail "merge job did not write $f"
done

# How often each stage ran, from the stage logs: trials logged and the sum of their wall times.
stage_work() {  # stage_work LOG: "<lines> trials, <seconds> s"
  python3 -c 'import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
seconds = sum(l.get("timing", {}).get("wall_s", 0) for l in lines)
print("%d trials, %.0f s" % (len(lines), seconds))' "$1"
}
work_of() { if [ -f "$1" ]; then stage_work "$1"; else echo "none"; fi; }
note_stage() {  # note_stage STAGE TASK_DIR: one machine, the array's tasks, <array>/train
  local tasks
  tasks=$(for i in 0 1 2; do work_of "$TMP/array/$2/$i/$1.log.jsonl"; done | paste -sd';' |
    sed 's/;/; /g')
  echo "note $1: one machine $(stage_work "$TMP/one/$1.log.jsonl"); tasks 0, 1, 2 ($2/): $tasks;" \
    "train/ $(work_of "$TMP/array/train/$1.log.jsonl")"
}
note_stage exploration explore
note_stage experience experience
note_stage trials shards
# Each stage ran once: every exploration and experience key in exactly one task of its array,
# none run again by the job that merged them (its log holds the merged lines, without timings)
# nor by a test shard.
for pair in exploration:explore experience:experience; do
  stage=${pair%%:*} dir=${pair##*:}
  python3 - "$TMP/one/$stage.log.jsonl" "$TMP/array/train/$stage.log.jsonl" \
    "$TMP"/array/"$dir"/*/"$stage".log.jsonl <<'PY' && echo "ok   $stage ran once: each key in one task of its array" || fail "$stage did not run exactly once"
import json, sys
one = [json.loads(l)["key"] for l in open(sys.argv[1])]
merged = [json.loads(l) for l in open(sys.argv[2])]
tasks = [json.loads(l)["key"] for f in sys.argv[3:] for l in open(f)]
rerun = [l["key"] for l in merged if "timing" in l]
sys.exit(0 if sorted(tasks) == sorted(one) and sorted(l["key"] for l in merged) == sorted(one)
         and not rerun else 1)
PY
done
for i in 0 1 2; do
  for stage in exploration experience; do
    [ -f "$TMP/array/shards/$i/$stage.log.jsonl" ] && fail "test shard $i ran the $stage stage again"
  done
done
[ -s "$TMP/array/train/stability_model.json" ] && echo "ok   the models were learned once, in the training job" ||
  fail "the training job wrote no stability_model.json"

# 3. The sweep mode: the same output folder (its training is done), two objects.
if [ "${GRASP_CLUSTER_SWEEP:-1}" = 1 ]; then
  sed 's/^  objects: .*/  objects: [007_tuna_fish_can, 009_gelatin_box]/' "$SMALL_CONFIG" >"$TMP/sweep.yaml"
  cp "$TMP/array/train/exploration.log.jsonl" "$TMP/train_exploration.before"
  started=$SECONDS
  "$GRASP" sweep --config "$TMP/sweep.yaml" --jobs "$(nproc)" --progress none --out "$TMP/one" \
    >/dev/null 2>"$TMP/one_sweep.err" || { fail "the one-machine sweep failed:"; cat "$TMP/one_sweep.err"; }
  echo "ok   one-machine grasp sweep in $((SECONDS - started)) s"
  jobs_before=$RECORDED_JOBS
  started=$SECONDS
  submitted=$(cd "$SOURCE_DIR" && GRASP_BIN="$GRASP" GRASP_PYTHON="$python" GRASP_CPUS_PER_TASK=1 \
    GRASP_TIME_LIMIT=00:30:00 experiments/slurm/reproduce_array.sh --sweep 3 "$TMP/array" \
    --config "$TMP/sweep.yaml" 2>&1) || { fail "reproduce_array.sh --sweep failed: $submitted"; exit 1; }
  echo "ok   $submitted"
  slurm_cluster_wait_idle "$kQueueTimeoutS" || fail "the sweep jobs did not finish"
  echo "ok   queue drained in $((SECONDS - started)) s"
  expect_completed $((jobs_before + 3 + 1 + 3 + 1 + 3 + 1))
  cmp -s "$TMP/train_exploration.before" "$TMP/array/train/exploration.log.jsonl" ||
    fail "the sweep's training jobs changed the training folder's exploration log"
  for f in sweep.json sweep/cal_0mm_0deg/trials.jsonl sweep/cal_0mm_0deg/summary.json \
           sweep/cal_10mm_2deg/trials.jsonl sweep/cal_10mm_2deg/summary.json; do
    if [[ $f == */summary.json ]] && same_summary "$TMP/one/$f" "$TMP/array/$f"; then
      echo "ok   the sweep merge job's $f is the one-machine sweep's (but for the CPU and wall seconds)"
    elif cmp -s "$TMP/one/$f" "$TMP/array/$f"; then
      echo "ok   the sweep merge job's $f is byte-identical to the one-machine sweep's"
    else
      fail "the sweep merge job's $f differs from the one-machine sweep's"
      diff "$TMP/one/$f" "$TMP/array/$f" | head -10
    fi
  done
  [ -s "$TMP/array/report/sweep.html" ] && echo "ok   the sweep merge job wrote report/sweep.html" ||
    fail "the sweep merge job did not write report/sweep.html"
fi

if (( FAILURES > 0 )); then
  for f in "$TMP"/array/slurm/*.out; do echo "--- $f (last lines)"; tail -5 "$f"; done
fi
finish "cluster checks"
