#!/usr/bin/env bash
# The formatting stays applied: every C++ file git tracks is clean under the repository's
# .clang-format (clang-format 14, Debian 12). Run from the source tree (ctest does); exit 77
# (skipped) without clang-format or outside a git checkout. To fix a failure:
#   git ls-files '*.cc' '*.h' | xargs clang-format -i
set -u
if ! command -v clang-format >/dev/null 2>&1; then
  echo "clang-format is not installed: skipping (./dev setup installs it)"
  exit 77
fi
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "not a git checkout: skipping"
  exit 77
fi
clang-format --version
git ls-files -z '*.cc' '*.h' | xargs -0 clang-format --dry-run -Werror
