#!/bin/bash
# Stands in for a GoogleTest program in gtest_suites_test.sh: lists suites and prints, per
# --gtest_filter, the summary gtest 1.12 prints for all-skipped, mixed, skipped-and-failed,
# failed, passed (with a disabled test) and a parameterised all-skipped suite.
case "$1" in
--gtest_list_tests) printf 'AllSkip.\n  A\n  B\nMixed.\n  A\n  B\nSkipFail.\n  A\n  B\nAllFail.\n  A\nPass.\n  A\n  DISABLED_Slow\nP/Param.\n  T/0  # GetParam() = 1\n'; exit 0;;
--gtest_filter=AllSkip.*) printf '[==========] 2 tests from 1 test suite ran. (0 ms total)\n[  PASSED  ] 0 tests.\n[  SKIPPED ] 2 tests, listed below:\n[  SKIPPED ] AllSkip.A\n[  SKIPPED ] AllSkip.B\n'; exit 0;;
--gtest_filter=Mixed.*) printf '[  PASSED  ] 1 test.\n[  SKIPPED ] 1 test, listed below:\n[  SKIPPED ] Mixed.B\n'; exit 0;;
--gtest_filter=SkipFail.*) printf '[  PASSED  ] 0 tests.\n[  SKIPPED ] 1 test, listed below:\n[  SKIPPED ] SkipFail.A\n[  FAILED  ] 1 test, listed below:\n[  FAILED  ] SkipFail.B\n\n 1 FAILED TEST\n'; exit 1;;
--gtest_filter=AllFail.*) printf '[  PASSED  ] 0 tests.\n[  FAILED  ] 1 test, listed below:\n[  FAILED  ] AllFail.A\n\n 1 FAILED TEST\n'; exit 1;;
--gtest_filter=Pass.*) printf '[  PASSED  ] 1 test.\n\n  YOU HAVE 1 DISABLED TEST\n\n'; exit 0;;
--gtest_filter=P/Param.*) printf '[  PASSED  ] 0 tests.\n[  SKIPPED ] 1 test, listed below:\n[  SKIPPED ] P/Param.T/0, where GetParam() = 1\n\n  YOU HAVE 1 DISABLED TEST\n\n'; exit 0;;
esac
echo "unexpected $*"; exit 2
