# CTest-time script (a TEST_INCLUDE_FILES entry written by tests/CMakeLists.txt): registers one
# CTest test per GoogleTest suite of the test program TEST_EXECUTABLE, so that a suite of short
# tests pays the program's start-up once (libpagmo's static initialisation alone is ~90 ms per
# process) instead of once per test. The list is cached in CTEST_FILE and refreshed when the
# program is newer. Disabled tests are registered one by one as disabled, as gtest_discover_tests
# does, so that ctest still names them.
#
# A suite is reported skipped only when none of its tests ran to a pass and none failed: the
# output then ends with gtest's list of skipped tests (SKIP_REGULAR_EXPRESSION overrides the exit
# code, so it must never match an output with failures -- gtest prints those after the skips).
if(NOT EXISTS "${TEST_EXECUTABLE}")
  add_test("${TEST_TARGET}_NOT_BUILT" "${TEST_TARGET}_NOT_BUILT")
  return()
endif()
if(NOT EXISTS "${CTEST_FILE}" OR "${TEST_EXECUTABLE}" IS_NEWER_THAN "${CTEST_FILE}"
   OR "${CMAKE_CURRENT_LIST_FILE}" IS_NEWER_THAN "${CTEST_FILE}")
  execute_process(COMMAND "${TEST_EXECUTABLE}" --gtest_list_tests
                  WORKING_DIRECTORY "${TEST_WORKING_DIR}" TIMEOUT 60
                  OUTPUT_VARIABLE listing ERROR_VARIABLE errors RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${TEST_EXECUTABLE} --gtest_list_tests failed (${rc}):\n${errors}")
  endif()
  set(skip_regex "\\[  PASSED  \\] 0 tests\\.\n\\[  SKIPPED \\] [0-9]+ tests?, listed below:\n(\\[  SKIPPED \\] [^\n]+\n)+(\n  YOU HAVE [0-9]+ DISABLED TESTS?\n\n)?$")
  set(script "")
  set(suites "")
  string(REPLACE "\n" ";" lines "${listing}")
  foreach(line IN LISTS lines)
    if(line MATCHES "^([^ ]+)\\.( .*)?$")  # "Suite." or "Typed/0.  # TypeParam = ..."
      set(suite "${CMAKE_MATCH_1}")
    elseif(line MATCHES "^  ([^ ]+)")  # "  Test" or "  Param/0  # GetParam() = ..."
      set(test "${CMAKE_MATCH_1}")
      list(FIND suites "${suite}" known)  # (if(IN_LIST) needs a policy ctest does not set)
      if(suite MATCHES "(^|/)DISABLED_" OR test MATCHES "^DISABLED_")
        string(REGEX REPLACE "(^|/|\\.)DISABLED_" "\\1" name "${suite}.${test}")
        string(APPEND script
               "add_test([==[${name}]==] [==[${TEST_EXECUTABLE}]==] [==[--gtest_filter=${suite}.${test}]==] --gtest_also_run_disabled_tests)\n"
               "set_tests_properties([==[${name}]==] PROPERTIES DISABLED TRUE WORKING_DIRECTORY [==[${TEST_WORKING_DIR}]==])\n")
      elseif(known EQUAL -1)
        list(APPEND suites "${suite}")
        string(APPEND script
               "add_test([==[${suite}]==] [==[${TEST_EXECUTABLE}]==] [==[--gtest_filter=${suite}.*]==])\n"
               "set_tests_properties([==[${suite}]==] PROPERTIES TIMEOUT ${TEST_TIMEOUT} WORKING_DIRECTORY [==[${TEST_WORKING_DIR}]==] SKIP_REGULAR_EXPRESSION [==[${skip_regex}]==])\n")
      endif()
    endif()
  endforeach()
  if(suites STREQUAL "")
    message(FATAL_ERROR "${TEST_EXECUTABLE} lists no test")
  endif()
  file(WRITE "${CTEST_FILE}" "${script}")
endif()
include("${CTEST_FILE}")
