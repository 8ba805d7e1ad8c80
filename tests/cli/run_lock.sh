#!/usr/bin/env bash
# The lock of a run folder (issue 31, docs/batch.md, "Locks"), on real stage commands of the small
# config (tests/cli/small_reproduce.yaml, with 50 exploration placements an object so that no
# stage ends during the test). Each holder is stopped (SIGSTOP: it keeps its locks, and spends no
# CPU) once it holds its lock, and killed with SIGKILL at the end; the test takes seconds:
#
# 1. While `grasp explore --out D` runs, a second writer of D (`grasp reproduce`, a shard of
#    `grasp explore`) exits 2 at once with one error line naming D and the first's pid and command.
# 2. After the first is killed with SIGKILL, D is free again: `grasp experience --out D` passes the
#    lock (and stops, as it should, at the missing prototypes.json); so it is after that one exits.
# 3. Shards 0/2 and 1/2 of `grasp explore` on one folder run side by side (both hold their locks
#    and keep running), while a second shard 1/2, a shard of another count and an unsharded writer
#    of that folder are refused naming the shard that holds it.
# 4. Shards of `grasp reproduce` on one folder without trained files do not both run the
#    (unsharded) training stages: the second is refused by the exploration log's lock.
#
# Usage: bash tests/cli/run_lock.sh path/to/grasp   (from the source tree; ctest does this)
set -u

GRASP=${1:?usage: run_lock.sh path/to/grasp}
SMALL_CONFIG=$(pwd)/tests/cli/small_reproduce.yaml
[[ -f $SMALL_CONFIG ]] || { echo "run from the source tree: no $SMALL_CONFIG"; exit 1; }
TMP=$(mktemp -d "${TMPDIR:-/tmp}/grasp_run_lock.XXXXXX")
CONFIG=$TMP/long_exploration.yaml
sed 's/exploration_placements: 1,/exploration_placements: 50,/' "$SMALL_CONFIG" >"$CONFIG"
grep -q 'exploration_placements: 50,' "$CONFIG" || { echo "FAIL: cannot lengthen $SMALL_CONFIG"; exit 1; }
PIDS=()
cleanup() {
  for pid in "${PIDS[@]+"${PIDS[@]}"}"; do kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null; done
  rm -rf "$TMP"
}
trap cleanup EXIT
FAILURES=0
LAST=""
fail() { echo "FAIL $CASE: $*"; FAILURES=$((FAILURES + 1)); }
begin() { CASE=$1; FAILURES_BEFORE=$FAILURES; }
passed() { (( FAILURES == FAILURES_BEFORE )) && echo "ok   $CASE: $*"; }

# start NAME ARGS...: `grasp ARGS` in the background (one thread, no progress), its pid in PID.
start() {
  local name=$1; shift
  "$GRASP" "$@" --jobs 1 --progress none >"$TMP/$name.out" 2>"$TMP/$name.err" &
  PID=$!
  PIDS+=("$PID")
}

# wait_for_lock FILE PID: waits (up to 60 s) until lock file FILE names PID, then stops PID
# (SIGSTOP); fails if PID ends first.
wait_for_lock() {
  local file=$1 pid=$2
  for (( i = 0; i < 600; i++ )); do
    if grep -q "^pid $pid " "$file" 2>/dev/null; then kill -STOP "$pid"; return 0; fi
    if ! kill -0 "$pid" 2>/dev/null; then
      fail "pid $pid ended before it held $file: $(tail -n 2 "$TMP"/*.err | tr '\n' ' ')"
      return 1
    fi
    sleep 0.1
  done
  fail "pid $pid did not hold $file within 60 s"
  return 1
}

# run ARGS...: `grasp ARGS` in the foreground, recording STATUS and ERR.
run() {
  "$GRASP" "$@" --jobs 1 --progress none >"$TMP/run.out" 2>"$TMP/run.err"
  STATUS=$?
  ERR=$(cat "$TMP/run.err")
}

# expect_refused NEEDLE...: the last run exited 2 with one error line, the last, holding each NEEDLE.
expect_refused() {
  (( STATUS == 2 )) || fail "exit status $STATUS, want 2; stderr: $ERR"
  local errors
  errors=$(grep -c 'error' <<<"$ERR")
  (( errors == 1 )) || fail "$errors error lines on stderr, want 1: $ERR"
  local last
  last=$(tail -n 1 <<<"$ERR")
  for needle in "$@"; do [[ $last == *"$needle"* ]] || fail "error line does not name '$needle': $last"; done
  LAST=$last
}

alive() { kill -0 "$1" 2>/dev/null || fail "pid $1 ($2) is not running any more: $(tail -n 2 "$TMP/$2.err")"; }

# --- 1. a second writer of a locked folder ---------------------------------------------------
begin second_writer
D=$TMP/run
start first explore --config "$CONFIG" --out "$D"
FIRST=$PID
if wait_for_lock "$D/.grasp-lock/folder.run" "$FIRST"; then
  run reproduce --config "$CONFIG" --out "$D"
  expect_refused "grasp: error: $D: run folder is locked by pid $FIRST on " "(grasp explore --config"
  run explore --config "$CONFIG" --shard 0/2 --out "$D"
  expect_refused "$D: run folder is locked by pid $FIRST "
  alive "$FIRST" first
fi
passed "a second writer and a shard exit 2 naming the first's pid: $LAST"

# --- 2. free again after SIGKILL -------------------------------------------------------------
begin free_after_sigkill
kill -9 "$FIRST"; wait "$FIRST" 2>/dev/null
run experience --config "$CONFIG" --out "$D"
expect_refused "$D/prototypes.json: missing"
# That writer took the lock and exited (status 2, after the lock): free again too.
run experience --config "$CONFIG" --out "$D"
expect_refused "$D/prototypes.json: missing"
passed "after kill -9 of pid $FIRST, and after a writer that exited, the next passes the lock: $LAST"

# --- 3. shards of one run share a folder -----------------------------------------------------
begin shards
S=$TMP/shards
start shard0 explore --config "$CONFIG" --shard 0/2 --out "$S"
SHARD0=$PID
# Each waits until it holds its shard's lock of the exploration log (its folder lock is taken
# before): both are in the same stage of one folder.
if wait_for_lock "$S/.grasp-lock/exploration.log.jsonl.shard-0-of-2" "$SHARD0"; then
  start shard1 explore --config "$CONFIG" --shard 1/2 --out "$S"
  SHARD1=$PID
  if wait_for_lock "$S/.grasp-lock/exploration.log.jsonl.shard-1-of-2" "$SHARD1"; then
    grep -q "^pid $SHARD0 " "$S/.grasp-lock/folder.shard-0-of-2" || fail "shard 0/2's folder lock"
    grep -q "^pid $SHARD1 " "$S/.grasp-lock/folder.shard-1-of-2" || fail "shard 1/2's folder lock"
    alive "$SHARD0" shard0
    alive "$SHARD1" shard1
    run explore --config "$CONFIG" --shard 1/2 --out "$S"
    expect_refused "$S: run folder is locked by pid $SHARD1 " "--shard 1/2"
    run explore --config "$CONFIG" --shard 1/3 --out "$S"
    expect_refused "$S: run folder is locked by pid "
    run explore --config "$CONFIG" --out "$S"
    expect_refused "$S: run folder is locked by pid "
    alive "$SHARD0" shard0
    alive "$SHARD1" shard1
  fi
fi
passed "shards 0/2 and 1/2 run side by side; a second 1/2, a 1/3 and an unsharded writer exit 2"
kill -9 "${SHARD0:-}" "${SHARD1:-}" 2>/dev/null; wait "${SHARD0:-}" "${SHARD1:-}" 2>/dev/null

# --- 4. shards of reproduce do not both train ------------------------------------------------
begin shards_do_not_both_train
T=$TMP/train
start train0 reproduce --config "$CONFIG" --shard 0/2 --out "$T"
TRAIN0=$PID
if wait_for_lock "$T/.grasp-lock/exploration.log.jsonl.run" "$TRAIN0"; then
  run reproduce --config "$CONFIG" --shard 1/2 --out "$T"
  expect_refused "$T/exploration.log.jsonl is locked by pid $TRAIN0 "
fi
passed "the second shard exits 2 at the exploration log: $LAST"
kill -9 "$TRAIN0" 2>/dev/null; wait "$TRAIN0" 2>/dev/null

if (( FAILURES > 0 )); then
  echo "$FAILURES check(s) failed"
  exit 1
fi
echo "all run-lock checks passed"
