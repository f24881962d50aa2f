cmake_minimum_required(VERSION 3.25)
project(fogcal VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "FOG triad recalibration without a turntable, judged by navigation")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FOGCAL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FOGCAL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(FOGCAL_WERROR "Treat warnings as errors" OFF)
option(FOGCAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOGCAL_CCACHE "Use ccache as the compiler launcher when it is installed" ON)
option(FOGCAL_PCH "Precompile the heavy third-party headers (Eigen, fmt, nlohmann, CLI11, gtest)" ON)
# Unity builds: each target compiles its sources in batches of FOGCAL_UNITY_BATCH files, so the
# templates (Eigen, nlohmann, CLI11, GoogleTest) are instantiated and optimised once per batch
# instead of once per file -- a clean build takes about a third of the time. File-local names
# must therefore be unique within a module (the build fails on a clash).
option(FOGCAL_UNITY "Compile each target's sources in unity batches" ON)
set(FOGCAL_UNITY_BATCH 8 CACHE STRING "Source files per unity batch")
if(FOGCAL_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${FOGCAL_UNITY_BATCH})
endif()
# libFuzzer harnesses (fuzz/): Clang only; the fogcal modules are instrumented for coverage and
# built with AddressSanitizer + UndefinedBehaviorSanitizer (preset `fuzz`, `make fuzz`), and the
# tests of the reader modules run in the same tree (tests/CMakeLists.txt). The whole sanitized
# suite has its own GCC tree (preset `asan`, `make test-asan`): under Clang's coverage
# instrumentation it ran 3.3 times longer (20.8 against 6.4 min).
option(FOGCAL_FUZZ "Build the libFuzzer harnesses of fuzz/ (Clang)" OFF)
if(FOGCAL_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FOGCAL_FUZZ needs Clang (libFuzzer): configure with the `fuzz` preset")
endif()

# Build type "Asan": the sanitizer build at -O1 -g1 (fast to compile, line-level stack traces).
set(CMAKE_CXX_FLAGS_ASAN "-O1 -g1" CACHE STRING "Flags of the Asan build type")
set(CMAKE_EXE_LINKER_FLAGS_ASAN "" CACHE STRING "")
set(CMAKE_SHARED_LINKER_FLAGS_ASAN "" CACHE STRING "")

# ccache keyed on paths relative to the source tree, so that a fresh clone elsewhere on the same
# machine hits the cache of an earlier one (CI clones anew every run). The cache itself lives in
# ccache's default folder ($HOME/.cache/ccache), which outlives the clone.
if(FOGCAL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(FOGCAL_CCACHE_PROGRAM ccache)
  if(FOGCAL_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
        CCACHE_NOHASHDIR=1 CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        ${FOGCAL_CCACHE_PROGRAM})
  endif()
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(pagmo REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(fmt REQUIRED)
find_package(TBB REQUIRED)

add_library(fogcal_warnings INTERFACE)
# Every target gets fmt's usage requirements (FMT_SHARED): a precompiled header is only reused
# by targets with identical definitions.
target_link_libraries(fogcal_warnings INTERFACE fmt::fmt)
target_compile_options(fogcal_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-deprecated-declarations
                       $<$<BOOL:${FOGCAL_WERROR}>:-Werror>)
if(FOGCAL_SANITIZE)
  # GCC 12 reports false maybe-uninitialized warnings in instrumented standard-library code.
  target_compile_options(fogcal_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(fogcal_warnings INTERFACE -fsanitize=address,undefined)
  # Under ASan Eigen stops assuming malloc is 16-byte aligned and over-allocates its own
  # buffers; libpagmo (a Debian binary, not sanitized) frees Eigen objects built the normal way.
  # glibc's malloc on x86-64 is 16-byte aligned, so keep Eigen's normal assumption.
  target_compile_definitions(fogcal_warnings INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(FOGCAL_FUZZ)
  # Coverage instrumentation without libFuzzer's main (the harnesses link -fsanitize=fuzzer);
  # UB stops the run so that libFuzzer reports it. Same Eigen note as FOGCAL_SANITIZE. A target
  # with the property FOGCAL_FUZZ_PLAIN is compiled without instrumentation (see below).
  set(FOGCAL_FUZZ_INSTRUMENTATION -fsanitize=fuzzer-no-link,address,undefined
      -fno-sanitize-recover=undefined)
  set(instrumented "$<NOT:$<BOOL:$<TARGET_PROPERTY:FOGCAL_FUZZ_PLAIN>>>")
  target_compile_options(fogcal_warnings INTERFACE
                         "$<${instrumented}:${FOGCAL_FUZZ_INSTRUMENTATION}>" -fno-omit-frame-pointer)
  target_link_options(fogcal_warnings INTERFACE -fsanitize=address,undefined)
  target_compile_definitions(fogcal_warnings INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # Two harnesses (the prior and mcs-scenario readers) link calib and with it optim and nav,
  # instrumented the bulk of the fuzz build; sim and noise are simulators and the Allan fit
  # around one reader each. They are compiled plain at -O0 (a quarter of the time), except the
  # files that hold the readers, compiled on their own and instrumented.
  # The coefficient-set reader lives in judge (it maps a recalibration's covariance through
  # calib's gauge), so judge is built plain too, its reader file instrumented.
  set(FOGCAL_FUZZ_PLAIN_MODULES noise sim optim nav calib judge)
  set(FOGCAL_FUZZ_READER_SOURCES ${PROJECT_SOURCE_DIR}/src/judge/coefficient_set.cpp
      ${PROJECT_SOURCE_DIR}/src/calib/prior.cpp
      ${PROJECT_SOURCE_DIR}/src/calib/mcs_study.cpp ${PROJECT_SOURCE_DIR}/src/noise/noise_model_file.cpp
      ${PROJECT_SOURCE_DIR}/src/sim/trajectory.cpp)
endif()

# Precompiled headers: the third-party headers every translation unit parses. One PCH is built
# per kind of target and reused by the others of that kind (same flags): libraries (position-
# independent), test programs (+ GoogleTest) and the CLI (+ CLI11).
set(FOGCAL_PCH_HEADERS <algorithm> <array> <cmath> <cstdint> <filesystem> <functional> <map>
    <memory> <optional> <string> <string_view> <vector> <Eigen/Core> <Eigen/Dense>
    <fmt/format.h> <nlohmann/json.hpp>)
# fogcal_use_pch(target kind [extra headers...]): the first target of a kind builds the PCH.
function(fogcal_use_pch target kind)
  if(NOT FOGCAL_PCH)
    return()
  endif()
  get_property(owner GLOBAL PROPERTY FOGCAL_PCH_OWNER_${kind})
  if(owner)
    target_precompile_headers(${target} REUSE_FROM ${owner})
  else()
    target_precompile_headers(${target} PRIVATE ${FOGCAL_PCH_HEADERS} ${ARGN})
    set_property(GLOBAL PROPERTY FOGCAL_PCH_OWNER_${kind} ${target})
  endif()
endfunction()

# The library: one concept per file, modules mirrored in include/fogcal/<module> and
# src/<module>. Each module is its own static library (fogcal_<module>) so that a module and its
# tests build without the rest; `fogcal::fogcal` is all of them.
set(FOGCAL_MODULES)
function(fogcal_add_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT sources)  # a module still being written: keep the target valid
    set(sources ${CMAKE_BINARY_DIR}/empty_${name}.cpp)
    file(WRITE ${sources} "")
  endif()
  add_library(fogcal_${name} STATIC ${sources})
  add_library(fogcal::${name} ALIAS fogcal_${name})
  # Public headers in include/; internal ones (detail) under src/, seen only inside the build.
  target_include_directories(fogcal_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:include>
                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_features(fogcal_${name} PUBLIC cxx_std_20)
  target_link_libraries(fogcal_${name} PUBLIC ${ARG_PUBLIC_DEPS}
                        PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:fogcal_warnings>)
  set_target_properties(fogcal_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  if(FOGCAL_FUZZ AND name IN_LIST FOGCAL_FUZZ_PLAIN_MODULES)
    target_compile_options(fogcal_${name} PRIVATE -O0)
    set_target_properties(fogcal_${name} PROPERTIES FOGCAL_FUZZ_PLAIN ON)
    fogcal_use_pch(fogcal_${name} library_plain)  # a PCH is only valid with its own flags
    foreach(source IN LISTS sources)
      if(source IN_LIST FOGCAL_FUZZ_READER_SOURCES)
        set_source_files_properties(${source} TARGET_DIRECTORY fogcal_${name} PROPERTIES
          SKIP_UNITY_BUILD_INCLUSION ON SKIP_PRECOMPILE_HEADERS ON
          COMPILE_OPTIONS "-O1;${FOGCAL_FUZZ_INSTRUMENTATION}")
      endif()
    endforeach()
  else()
    fogcal_use_pch(fogcal_${name} library)
  endif()
  set(FOGCAL_MODULES ${FOGCAL_MODULES} fogcal_${name} PARENT_SCOPE)
endfunction()

fogcal_add_module(core PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE_DEPS fmt::fmt)
fogcal_add_module(geo PUBLIC_DEPS fogcal_core)
fogcal_add_module(noise PUBLIC_DEPS fogcal_geo PRIVATE_DEPS fmt::fmt)
fogcal_add_module(model PUBLIC_DEPS fogcal_geo nlohmann_json::nlohmann_json PRIVATE_DEPS fmt::fmt)
fogcal_add_module(io PUBLIC_DEPS fogcal_model PRIVATE_DEPS fmt::fmt)
fogcal_add_module(sim PUBLIC_DEPS fogcal_model fogcal_io fogcal_noise PRIVATE_DEPS fmt::fmt)
fogcal_add_module(optim PUBLIC_DEPS fogcal_core PRIVATE_DEPS Pagmo::pagmo Ceres::ceres fmt::fmt TBB::tbb)
fogcal_add_module(nav PUBLIC_DEPS fogcal_model fogcal_io PRIVATE_DEPS fmt::fmt TBB::tbb)
fogcal_add_module(calib PUBLIC_DEPS fogcal_model fogcal_io fogcal_sim fogcal_optim fogcal_nav
                  PRIVATE_DEPS Ceres::ceres fmt::fmt TBB::tbb)
fogcal_add_module(judge PUBLIC_DEPS fogcal_sim fogcal_nav fogcal_calib PRIVATE_DEPS fmt::fmt TBB::tbb)
fogcal_add_module(report PUBLIC_DEPS fogcal_calib fogcal_nav fogcal_optim fogcal_noise fogcal_judge
                  PRIVATE_DEPS fmt::fmt TBB::tbb)
# The version and git commit that reports are stamped with (report/build_info.hpp), refreshed at
# every build.
set(FOGCAL_BUILD_INFO ${CMAKE_BINARY_DIR}/generated/fogcal_build_info.hpp)
add_custom_target(fogcal_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${FOGCAL_BUILD_INFO}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${FOGCAL_BUILD_INFO} VERBATIM)
add_dependencies(fogcal_report fogcal_build_info)
# Compiled on its own: the first edit of a clean checkout turns the commit "-dirty", and the one
# file that includes the header recompiles instead of a unity batch of eight.
set_source_files_properties(src/report/build_info.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(fogcal_report PRIVATE ${CMAKE_BINARY_DIR}/generated)

add_library(fogcal INTERFACE)
add_library(fogcal::fogcal ALIAS fogcal)
target_link_libraries(fogcal INTERFACE ${FOGCAL_MODULES})

add_subdirectory(apps/fogcal)
if(FOGCAL_FUZZ)
  add_subdirectory(fuzz)
endif()

if(FOGCAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # The CI preset makes the formatting check one of the tests.
  option(FOGCAL_FORMAT_CHECK "Add a test that fails when a source file is not clang-formatted" OFF)
  if(FOGCAL_FORMAT_CHECK)
    find_program(FOGCAL_CLANG_FORMAT clang-format REQUIRED)
    file(GLOB_RECURSE FOGCAL_FORMATTED_SOURCES CONFIGURE_DEPENDS
         ${PROJECT_SOURCE_DIR}/include/*.hpp ${PROJECT_SOURCE_DIR}/src/*.hpp
         ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/apps/*.hpp
         ${PROJECT_SOURCE_DIR}/apps/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp
         ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/bench/*.cpp
         ${PROJECT_SOURCE_DIR}/examples/*.cpp ${PROJECT_SOURCE_DIR}/fuzz/*.hpp
         ${PROJECT_SOURCE_DIR}/fuzz/*.cpp)
    add_test(NAME clang_format COMMAND ${FOGCAL_CLANG_FORMAT} --dry-run -Werror
             ${FOGCAL_FORMATTED_SOURCES})
  endif()
endif()
if(FOGCAL_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Install and export a CMake package: find_package(fogcal) + fogcal::fogcal.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS fogcal ${FOGCAL_MODULES} EXPORT fogcalTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/fogcal DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT fogcalTargets NAMESPACE fogcal:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fogcal)
configure_package_config_file(cmake/fogcalConfig.cmake.in ${CMAKE_BINARY_DIR}/fogcalConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fogcal)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/fogcalConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/fogcalConfig.cmake ${CMAKE_BINARY_DIR}/fogcalConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fogcal)
