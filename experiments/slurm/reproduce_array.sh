#!/usr/bin/env bash
# Runs the paper reproduction on Slurm, a job per stage, each once and after the one before it:
# the exploration trials as a job array (`grasp explore --shard`); a prototype job that merges
# their logs and learns the dictionary; the experience trials as a job array (`grasp experience
# --shard`); a training job that merges their logs and trains the models into <out>/train; the
# test trials as a job array, each task starting from a copy of the trained files (`grasp
# reproduce` resumes after them); then a merge job that builds the canonical results file, the
# summary and the report. See docs/batch.md.
#
#   experiments/slurm/reproduce_array.sh [--sweep] [shards] [output dir] [extra flags...]
#
# With --sweep the test array runs `grasp sweep --shard` instead (docs/experiment.md, "Sweep":
# every level of the config's sweep block, each task its shard of every level's trials into
# <out>/shards/<i>/sweep/<level>/), and the merge job merges each level's shard logs into
# <out>/sweep/<level>/, copies the trained files into <out> and runs `grasp sweep` there, which
# finds every trial done and writes the levels' summaries, sweep.json and the sweep page. The
# training stages are the same jobs as without --sweep: pointed at the output folder of an
# earlier run of the same config, they find their work done and the sweep reuses its models.
#
# Run it on the login node from the repository root (it submits the jobs and returns). Each task
# appends to its own log, so a task that is preempted or killed can simply be resubmitted
# (`sbatch --array=<i> ...`, or rerun this script): it resumes where it stopped. The merge job
# runs only if every task succeeded (afterok), the array only if training did.
#
# Environment: GRASP_BIN (default build/bin/grasp), GRASP_YCB_DIR (the YCB mirror),
# GRASP_PYTHON (a python3 with matplotlib, default python3),
# SLURM_PARTITION / SLURM_ACCOUNT (optional), GRASP_CPUS_PER_TASK (default 8),
# GRASP_TIME_LIMIT (default 02:00:00).
set -euo pipefail

mode=reproduce
if [ "${1:-}" = --sweep ]; then mode=sweep; shift; fi
shards=${1:-8}
out=${2:-results/array}
shift $(( $# > 2 ? 2 : $# ))
extra=("$@")

bin=${GRASP_BIN:-build/bin/grasp}
python=${GRASP_PYTHON:-python3}
cpus=${GRASP_CPUS_PER_TASK:-8}
time_limit=${GRASP_TIME_LIMIT:-02:00:00}
# The report script of this checkout, wherever the jobs start.
report_script=$(cd "$(dirname "${BASH_SOURCE[0]}")/../report" && pwd)/make_report.py
[ -x "$bin" ] || { echo "reproduce_array.sh: error: $bin not found; build first (./dev build)" >&2; exit 2; }
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "reproduce_array.sh: error: shards must be a positive integer, got '$shards'" >&2; exit 2; }
[ -n "${GRASP_YCB_DIR:-}" ] || echo "reproduce_array.sh: warning: GRASP_YCB_DIR is unset: the run uses the built-in stand-in objects" >&2
"$python" -c 'import matplotlib' >/dev/null 2>&1 || echo "reproduce_array.sh: warning: $python has no matplotlib here: the merge job's report may fail (set GRASP_PYTHON)" >&2
mkdir -p "$out/shards" "$out/slurm"

common=(--parsable --export=ALL)
[ -n "${SLURM_PARTITION:-}" ] && common+=(--partition "$SLURM_PARTITION")
[ -n "${SLURM_ACCOUNT:-}" ] && common+=(--account "$SLURM_ACCOUNT")

# printf %q keeps the extra flags intact inside the --wrap command lines. The training job gets
# them without --snapshots, which only the test stage has.
extra_quoted=$(printf ' %q' "${extra[@]+"${extra[@]}"}")
train_extra=()
for (( i = 0; i < ${#extra[@]}; i++ )); do
  case "${extra[$i]}" in
    --snapshots) i=$((i + 1)) ;;
    --snapshots=*) ;;
    *) train_extra+=("${extra[$i]}") ;;
  esac
done
train_extra_quoted=$(printf ' %q' "${train_extra[@]+"${train_extra[@]}"}")
q_bin=$(printf '%q' "$bin")
q_out=$(printf '%q' "$out")

# Every stage once, each after the one before it (afterok). The training folder <out>/train ends
# up as a one-machine `grasp train` leaves it: the array stages' logs are merged into its stage
# logs, so the single jobs find every trial done and only learn (docs/batch.md).
array_task=\${SLURM_ARRAY_TASK_ID}
# Stage 1: exploration, shard i of N into <out>/explore/<i>.
explore_job=$(sbatch "${common[@]}" \
  --job-name grasp-explore --array "0-$((shards - 1))" \
  --cpus-per-task "$cpus" --time "$time_limit" --output "$out/slurm/explore-%a.out" \
  --wrap "$q_bin explore --shard $array_task/$shards --jobs $cpus --progress log \
--out $q_out/explore/$array_task$train_extra_quoted")
# Stage 2: the exploration logs merged into <out>/train, then the prototype dictionary.
prototypes_job=$(sbatch "${common[@]}" \
  --job-name grasp-prototypes --dependency "afterok:$explore_job" \
  --cpus-per-task 1 --time "$time_limit" --output "$out/slurm/prototypes.out" \
  --wrap "set -e; mkdir -p $q_out/train && $q_bin merge --out $q_out/train/exploration.log.jsonl \
$q_out/explore/*/exploration.log.jsonl && $q_bin learn-prototypes --progress log \
--out $q_out/train$train_extra_quoted")
# Stage 3: experience with the dictionary, shard i of N into <out>/experience/<i>.
experience_job=$(sbatch "${common[@]}" \
  --job-name grasp-experience --array "0-$((shards - 1))" --dependency "afterok:$prototypes_job" \
  --cpus-per-task "$cpus" --time "$time_limit" --output "$out/slurm/experience-%a.out" \
  --wrap "set -e; mkdir -p $q_out/experience/$array_task && cp $q_out/train/prototypes.json \
$q_out/experience/$array_task/ && $q_bin experience --shard $array_task/$shards --jobs $cpus \
--progress log --out $q_out/experience/$array_task$train_extra_quoted")
# Stage 4: the experience logs merged into <out>/train, then the classifiers and predictors.
train_job=$(sbatch "${common[@]}" \
  --job-name grasp-train --dependency "afterok:$experience_job" \
  --cpus-per-task "$cpus" --time "$time_limit" --output "$out/slurm/train.out" \
  --wrap "set -e; $q_bin merge --out $q_out/train/experience.log.jsonl \
$q_out/experience/*/experience.log.jsonl && $q_bin train --jobs $cpus --progress log \
--out $q_out/train$train_extra_quoted")

# What a shard copies from the training job: the canonical stage files and the models, not the
# stage logs, so that a shard's logs hold only its own work.
trained=(exploration.jsonl prototypes.json experience.jsonl stability_model.json predictor.json
         naive_predictor.json residual_predictor.json vision_stability_model.json turn_detector.json training_report.json
         run.json)
copy_trained="mkdir -p $q_out/shards/\${SLURM_ARRAY_TASK_ID}"
for f in "${trained[@]}"; do
  copy_trained+=" && cp $q_out/train/$f $q_out/shards/\${SLURM_ARRAY_TASK_ID}/"
done

if [ "$mode" = sweep ]; then
  # Stage 5 of a sweep: shard i of N of every level's trials into $out/shards/<i>/sweep/<level>/
  # (`grasp sweep --shard`: with the trained files in place, only the levels' trials).
  array_job=$(sbatch "${common[@]}" \
    --job-name grasp-sweep --array "0-$((shards - 1))" --dependency "afterok:$train_job" \
    --cpus-per-task "$cpus" --time "$time_limit" \
    --output "$out/slurm/sweep-%a.out" \
    --wrap "set -e; $copy_trained && $q_bin sweep --shard \${SLURM_ARRAY_TASK_ID}/$shards \
--jobs $cpus --progress log --out $q_out/shards/\${SLURM_ARRAY_TASK_ID}$train_extra_quoted")
  # The merge job: each level's shard logs merged into <out>/sweep/<level>/trials.log.jsonl (a
  # finished log: every key done, with its timing for the level's accounting), the trained files beside them, then `grasp sweep`, which runs
  # nothing and writes each level's canonical trials and summary, sweep.json and the sweep page:
  # the bytes a one-machine `grasp sweep` writes.
  copy_to_out=""
  for f in "${trained[@]}"; do copy_to_out+=" && cp $q_out/train/$f $q_out/"; done
  merge_job=$(sbatch "${common[@]}" \
    --job-name grasp-sweep-merge --dependency "afterok:$array_job" \
    --cpus-per-task 1 --time 00:20:00 --output "$out/slurm/sweep-merge.out" \
    --wrap "set -e; true$copy_to_out; \
for level in \$(ls -d $q_out/shards/*/sweep/*/ | xargs -n 1 basename | sort -u); do \
mkdir -p $q_out/sweep/\$level && $q_bin merge --keep-timing --out $q_out/sweep/\$level/trials.log.jsonl \
$q_out/shards/*/sweep/\$level/trials.log.jsonl; done; \
GRASP_PYTHON=$(printf '%q' "$python") $q_bin sweep --jobs 1 --progress log --out $q_out$train_extra_quoted")
  echo "submitted exploration array $explore_job, prototype job $prototypes_job, experience array $experience_job, training job $train_job, sweep array $array_job ($shards shards each) and merge job $merge_job; results in $out/ (sweep.json, report/sweep.html)"
  exit 0
fi

# Stage 5: shard i of N writes $out/shards/<i>/ (its trial log and canonical trials file); `grasp
# reproduce --shard` runs only the keys of that shard (stable hash rule, docs/batch.md) and, with
# the trained files in place, only the test stage (the config hash must match: same flags).
array_job=$(sbatch "${common[@]}" \
  --job-name grasp-reproduce --array "0-$((shards - 1))" --dependency "afterok:$train_job" \
  --cpus-per-task "$cpus" --time "$time_limit" \
  --output "$out/slurm/shard-%a.out" \
  --wrap "set -e; $copy_trained && $q_bin reproduce --shard \${SLURM_ARRAY_TASK_ID}/$shards \
--jobs $cpus --progress log --out $q_out/shards/\${SLURM_ARRAY_TASK_ID}$extra_quoted")

# The merge job: canonical trials (rejects disagreeing duplicates), the run's settings (every
# shard ran the same config: grasp summarize takes the stable threshold and the run's facts from
# run.json) and the training stage's files beside them, the stages' logs merged with their
# timing (the summary's accounting, docs/performance.md), then the summary (BuildSummary: the bytes
# a one-machine `grasp reproduce` writes) and the report.
merge_job=$(sbatch "${common[@]}" \
  --job-name grasp-merge --dependency "afterok:$array_job" \
  --cpus-per-task 1 --time 00:20:00 --output "$out/slurm/merge.out" \
  --wrap "set -e; $(printf '%q' "$bin") merge --out $(printf '%q' "$out")/trials.jsonl $(printf '%q' "$out")/shards/*/trials.jsonl \
&& cp $(printf '%q' "$out")/shards/0/run.json $(printf '%q' "$out")/train/exploration.jsonl \
$(printf '%q' "$out")/train/experience.jsonl $(printf '%q' "$out")/train/training_report.json \
$(printf '%q' "$out")/ \
&& $q_bin merge --keep-timing --out $q_out/exploration.log.jsonl $q_out/explore/*/exploration.log.jsonl \
&& $q_bin merge --keep-timing --out $q_out/experience.log.jsonl $q_out/experience/*/experience.log.jsonl \
&& $q_bin merge --keep-timing --out $q_out/trials.log.jsonl $q_out/shards/*/trials.log.jsonl \
&& $(printf '%q' "$bin") summarize $(printf '%q' "$out")/trials.jsonl --out $(printf '%q' "$out")/summary.json \
&& $(printf '%q' "$python") $(printf '%q' "$report_script") --summary $(printf '%q' "$out")/summary.json \
--out-dir $(printf '%q' "$out")/report")

echo "submitted exploration array $explore_job, prototype job $prototypes_job, experience array $experience_job, training job $train_job, test array $array_job ($shards shards each) and merge job $merge_job; results in $out/"
