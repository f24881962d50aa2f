#!/usr/bin/env bash
# Self-test of fuzz/run.sh: on the planted harness (fuzz_selftest_planted) a seed corpus holding
# the planted input must make run.sh exit non-zero and say FOUND, and a corpus without it (the
# harness then only meets fogcal::InputError, the accepted outcome) must pass.
# Usage: fuzz/selftest/run_test.sh [BUILD_DIR]
set -u
build=${1:-build-fuzz}
here=$(cd "$(dirname "$0")" && pwd)
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
mkdir -p "$root/corpus/selftest_planted" "$root/dict"
: > "$root/dict/selftest_planted.dict"
printf 'just text\n' > "$root/corpus/selftest_planted/benign"
ok=1
rm -rf "$build/fuzz-work/selftest_planted"
FUZZ_ROOT=$root "$here/../run.sh" 2 "$build" selftest_planted > "$root/clean.log" 2>&1 ||
  { echo "selftest: run.sh failed on a harness without findings:"; cat "$root/clean.log"; ok=0; }
printf 'xx PLANTED xx\n' > "$root/corpus/selftest_planted/planted"
rm -rf "$build/fuzz-work/selftest_planted"
if FUZZ_ROOT=$root "$here/../run.sh" 2 "$build" selftest_planted > "$root/found.log" 2>&1; then
  echo "selftest: run.sh passed a harness whose corpus holds a crashing input:"
  cat "$root/found.log"
  ok=0
elif ! grep -q "FOUND" "$root/found.log"; then
  echo "selftest: run.sh failed without reporting the finding:"
  cat "$root/found.log"
  ok=0
fi
rm -rf "$build/fuzz-work/selftest_planted"
[ $ok = 1 ] && echo "selftest: run.sh reports a planted finding and passes a clean harness"
[ $ok = 1 ]
