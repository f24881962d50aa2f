#!/usr/bin/env bash
# Self-test of fuzz/run.sh: with the planted input (fuzz/selftest/planted_fuzz.cpp) in the seed
# corpus of the planted harness, run.sh must exit non-zero, say FOUND and leave the reproducer
# (crash-*) in the harness's work folder. (From a seed without the word, libFuzzer finds it by
# itself in a few thousand executions, so no corpus of this harness is "clean"; the real
# harnesses' smoke run shows that run.sh passes when nothing is found.)
# Usage: fuzz/selftest/run_test.sh [BUILD_DIR]
set -u
build=${1:-build-fuzz}
here=$(cd "$(dirname "$0")" && pwd)
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
name=selftest_planted
work=$build/fuzz-work/$name
mkdir -p "$root/corpus/$name" "$root/dict"
printf '"text"\n' > "$root/dict/$name.dict"
printf 'xx PLANTED xx\n' > "$root/corpus/$name/planted"
rm -rf "$work"
ok=1
if FUZZ_ROOT=$root "$here/../run.sh" 5 "$build" "$name" > "$root/out.log" 2>&1; then
  echo "selftest: run.sh passed a harness whose corpus holds a crashing input:"
  ok=0
elif ! grep -q "FOUND" "$root/out.log"; then
  echo "selftest: run.sh failed without reporting the finding:"
  ok=0
elif ! ls "$work"/crash-* > /dev/null 2>&1; then
  echo "selftest: run.sh reported the finding but no reproducer was written:"
  ok=0
fi
[ $ok = 1 ] || cat "$root/out.log"
rm -rf "$work"
[ $ok = 1 ] && echo "selftest: run.sh reports a planted finding with its reproducer"
[ $ok = 1 ]
