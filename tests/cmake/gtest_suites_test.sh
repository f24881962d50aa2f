#!/usr/bin/env bash
# Checks cmake/gtest_suites.cmake (one CTest test per GoogleTest suite) on a stand-in program: a
# suite is skipped only when nothing in it passed or failed, any failure fails it, disabled tests
# are listed one by one. Usage: gtest_suites_test.sh PATH/TO/gtest_suites.cmake
set -euo pipefail
script=${1:?usage: gtest_suites_test.sh PATH/TO/gtest_suites.cmake}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/CTestTestfile.cmake" <<CTEST
set(TEST_TARGET fake)
set(TEST_EXECUTABLE [==[$here/fake_gtest.sh]==])
set(TEST_WORKING_DIR [==[$work]==])
set(TEST_TIMEOUT 60)
set(CTEST_FILE [==[$work/fake_tests.cmake]==])
include([==[$script]==])
CTEST
out=$(cd "$work" && ctest 2>&1 || true)
expect() {  # name status
  if ! grep -Eq "Test +#[0-9]+: $1 \.+ *\**$2" <<<"$out"; then
    echo "gtest_suites: expected $1 to be $2; ctest said:"; echo "$out"; exit 1
  fi
}
expect AllSkip Skipped
expect Mixed Passed
expect SkipFail Failed
expect AllFail Failed
expect Pass Passed
expect 'Pass\.Slow' 'Not Run \(Disabled\)'
expect 'P/Param' Skipped
echo "gtest_suites: 7 suites registered and judged as expected"
