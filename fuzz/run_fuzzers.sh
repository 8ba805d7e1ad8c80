#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, -fsanitize=fuzzer,address,undefined) in their own build
# directory and runs each for a bounded time on a copy of its seed corpus.
#
#   fuzz/run_fuzzers.sh [seconds per fuzzer, default 30] [fuzzer names...]
#
# Environment: GRASP_FUZZ_BUILD_DIR (default build-fuzz), GRASP_FUZZ_JOBS (build jobs, default 2),
# GRASP_FUZZ_SIM=OFF leaves out the sim fuzzers (trial results, camera config, PNG, URDF, YCB
# manifest) and Bullet/OSMesa; GRASP_FUZZ_STEP=build only configures and builds,
# GRASP_FUZZ_STEP=run only runs (what the ctest label `fuzz` does: one build test, then one test
# per fuzzer);
# GRASP_FUZZ_LAUNCHER is passed on as CMAKE_CXX_COMPILER_LAUNCHER (e.g. ccache);
# GRASP_FUZZ_SEED (default 1) is libFuzzer's -seed, so a finding in CI replays with the same
# seed; 0 lets libFuzzer pick one per run, for exploratory runs.
# Leaks inside third-party libraries that the harnesses cannot fix are suppressed, with the
# reason, in tests/lsan_suppressions.txt.
# Replays fuzz/regressions/<name>/ (inputs of past findings), then fuzzes. Prints one line per
# fuzzer with its run count; exits 1 if any fuzzer found a crash, a leak, a sanitizer report, a
# timeout or an out-of-memory (the input is kept in <build>/fuzz/findings/).
set -euo pipefail

seconds="${1:-30}"
shift || true
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${GRASP_FUZZ_BUILD_DIR:-${root}/build-fuzz}"
jobs="${GRASP_FUZZ_JOBS:-2}"
sim="${GRASP_FUZZ_SIM:-ON}"
step="${GRASP_FUZZ_STEP:-all}"

all=(stability_model tactile_predictor tactile_reading)
if [[ "${sim}" == "ON" ]]; then all+=(trial_results camera_config png urdf ycb_manifest); fi
names=("$@")
if [[ ${#names[@]} -eq 0 ]]; then names=("${all[@]}"); fi

if [[ "${step}" != "run" ]]; then
  if ! command -v clang++ >/dev/null; then
    echo "run_fuzzers.sh: clang++ not found (./dev setup installs clang and libclang-rt-14-dev)" >&2
    exit 1
  fi
  launcher=()
  if [[ -n "${GRASP_FUZZ_LAUNCHER:-}" ]]; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER="${GRASP_FUZZ_LAUNCHER}"
              -DCMAKE_C_COMPILER_LAUNCHER="${GRASP_FUZZ_LAUNCHER}")
  fi
  # -O1 with assertions (no NDEBUG): Eigen's and nlohmann's own checks stay on while fuzzing.
  # -gline-tables-only: the sanitizers' stack traces name file and line, all they read; full -g
  # (variables and types, for gdb) costs about a sixth more compile time on the Eigen-heavy files.
  cmake -S "${root}" -B "${build}" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DGRASP_BUILD_FUZZERS=ON \
    -DGRASP_BUILD_SIM="${sim}" -DGRASP_BUILD_PYTHON=OFF \
    -DGRASP_BUILD_TESTS=OFF -DGRASP_BUILD_BENCHMARKS=OFF -DGRASP_WERROR=ON "${launcher[@]}" >/dev/null
  targets=()
  for name in "${names[@]}"; do targets+=("${name}_fuzzer"); done
  cmake --build "${build}" -j "${jobs}" --target "${targets[@]}"
fi
if [[ "${step}" == "build" ]]; then exit 0; fi

status=0
seed="${GRASP_FUZZ_SEED:-1}"
export LSAN_OPTIONS="suppressions=${root}/tests/lsan_suppressions.txt${LSAN_OPTIONS:+:${LSAN_OPTIONS}}"
mkdir -p "${build}/fuzz/findings"
for name in "${names[@]}"; do
  corpus="${build}/fuzz/corpus/${name}"  # a working copy: the committed seeds stay small
  mkdir -p "${corpus}"
  cp -n "${root}/fuzz/corpus/${name}/"* "${corpus}/" 2>/dev/null || true
  log="${build}/fuzz/${name}.log"
  set +e
  # First the inputs of past findings (fuzz/regressions/<name>/): each must run cleanly.
  if compgen -G "${root}/fuzz/regressions/${name}/*" >/dev/null; then
    if ! "${build}/fuzz/${name}_fuzzer" -rss_limit_mb=2048 -timeout=10 \
        "${root}/fuzz/regressions/${name}/"* >"${log}.regressions" 2>&1; then
      printf '%-18s FINDING  a past finding came back, see %s\n' "${name}" "${log}.regressions"
      status=1
    fi
  fi
  "${build}/fuzz/${name}_fuzzer" -seed="${seed}" -max_total_time="${seconds}" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="${build}/fuzz/findings/${name}-" \
    "${corpus}" \
    >"${log}" 2>&1
  rc=$?
  set -e
  runs="$(grep -E '^stat::number_of_executed_units:' "${log}" | awk '{print $2}' || true)"
  cov="$(grep -oE 'cov: [0-9]+' "${log}" | tail -1 | awk '{print $2}' || true)"
  if [[ ${rc} -eq 0 ]]; then
    printf '%-18s ok       runs %-9s cov %-6s (%ss)\n' "${name}" "${runs:-?}" "${cov:-?}" "${seconds}"
  else
    printf '%-18s FINDING  runs %-9s exit %s, see %s\n' "${name}" "${runs:-?}" "${rc}" "${log}"
    grep -E 'ERROR|grasp fuzz finding|runtime error|Test unit written' "${log}" | head -5 || true
    status=1
  fi
done
exit "${status}"
