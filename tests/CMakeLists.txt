find_package(GTest REQUIRED)
include(GoogleTest)
# One test program per module: tests/<module>/*_test.cpp -> fogcal_<module>_tests.
file(GLOB FOGCAL_TEST_MODULES LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
# The Clang fuzz tree (FOGCAL_FUZZ) also runs the tests of the modules below the readers under
# ASan + UBSan (`ctest --preset fuzz`, part of `make test`); the whole suite runs sanitized in the
# GCC tree of `make test-asan`.
set(FOGCAL_FUZZ_TEST_MODULES core geo model io)
add_custom_target(fogcal_tests)
set(FOGCAL_TEST_TIMEOUT 600)  # seconds, per CTest test (a suite or a test)

# FOGCAL_CTEST_PER_SUITE: one CTest test per GoogleTest suite (cmake/gtest_suites.cmake) instead
# of one per test. Every test program that links the optimisers loads libpagmo, whose static
# initialisation costs ~90 ms per process: with 206 such tests that was ~20 s of the Release
# suite's ~110 test-seconds. Off in the sanitizer trees, whose tests are 10-50x slower, so that
# start-up does not count there and each test keeps its own timeout and place in the schedule.
if(FOGCAL_SANITIZE OR FOGCAL_FUZZ)
  set(per_suite_default OFF)
else()
  set(per_suite_default ON)
endif()
option(FOGCAL_CTEST_PER_SUITE "Register one CTest test per GoogleTest suite" ${per_suite_default})
function(fogcal_add_gtest_suites target)
  set(include_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_suites_include.cmake)
  file(GENERATE OUTPUT ${include_file} CONTENT
       "set(TEST_TARGET [==[${target}]==])
set(TEST_EXECUTABLE [==[$<TARGET_FILE:${target}>]==])
set(TEST_WORKING_DIR [==[${CMAKE_CURRENT_BINARY_DIR}]==])
set(TEST_TIMEOUT ${FOGCAL_TEST_TIMEOUT})
set(CTEST_FILE [==[${CMAKE_CURRENT_BINARY_DIR}/${target}_suites_tests.cmake]==])
include([==[${PROJECT_SOURCE_DIR}/cmake/gtest_suites.cmake]==])
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include_file})
endfunction()
# The registration itself, on a stand-in program (tests/cmake/).
add_test(NAME gtest_suites_registration
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/gtest_suites_test.sh
                 ${PROJECT_SOURCE_DIR}/cmake/gtest_suites.cmake)
foreach(module IN LISTS FOGCAL_TEST_MODULES)
  if(FOGCAL_FUZZ AND NOT module IN_LIST FOGCAL_FUZZ_TEST_MODULES)
    continue()
  endif()
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${module})
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
    if(sources)
      add_executable(fogcal_${module}_tests ${sources})
      if(TARGET fogcal_${module} AND NOT module STREQUAL "cli")
        set(lib fogcal_${module})
      else()
        set(lib fogcal)  # e.g. tests/cli: the whole library and the CLI
      endif()
      # Every test program may build data with the simulator (a foundation module).
      target_link_libraries(fogcal_${module}_tests PRIVATE ${lib} fogcal_sim GTest::gtest_main fmt::fmt
                            TBB::tbb fogcal_warnings)
      target_include_directories(fogcal_${module}_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
      fogcal_use_pch(fogcal_${module}_tests test <gtest/gtest.h>)
      target_compile_definitions(fogcal_${module}_tests PRIVATE
        FOGCAL_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
        FOGCAL_CLI="$<TARGET_FILE:fogcal_cli>")
      if(module STREQUAL "cli")
        add_dependencies(fogcal_${module}_tests fogcal_cli)
      endif()
      add_dependencies(fogcal_tests fogcal_${module}_tests)
      if(FOGCAL_CTEST_PER_SUITE)
        fogcal_add_gtest_suites(fogcal_${module}_tests)
      else()
        gtest_discover_tests(fogcal_${module}_tests DISCOVERY_MODE PRE_TEST
                             PROPERTIES TIMEOUT ${FOGCAL_TEST_TIMEOUT})
      endif()
    endif()
  endif()
endforeach()
