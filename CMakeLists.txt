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

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(pagmo REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(fmt REQUIRED)
find_package(TBB REQUIRED)

add_library(fogcal_warnings INTERFACE)
target_compile_options(fogcal_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-deprecated-declarations
                       $<$<BOOL:${FOGCAL_WERROR}>:-Werror>)
if(FOGCAL_SANITIZE)
  # GCC 12 reports false maybe-uninitialized warnings in instrumented standard-library code.
  target_compile_options(fogcal_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined -Wno-maybe-uninitialized)
  target_link_options(fogcal_warnings INTERFACE -fsanitize=address,undefined)
  # Under ASan Eigen stops assuming malloc is 16-byte aligned and over-allocates its own
  # buffers; libpagmo (a Debian binary, not sanitized) frees Eigen objects built the normal way.
  # glibc's malloc on x86-64 is 16-byte aligned, so keep Eigen's normal assumption.
  target_compile_definitions(fogcal_warnings INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# The library: one concept per file, modules mirrored in include/fogcal/<module> and
# src/<module>. Each module is its own static library (fogcal_<module>) so that a module and its
# tests build without the rest; `fogcal::fogcal` is all of them.
set(FOGCAL_MODULES)
function(fogcal_add_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT sources)  # a module still being written: keep the target valid
    set(sources ${CMAKE_BINARY_DIR}/empty_${name}.cpp)
    file(WRITE ${sources} "")
  endif()
  add_library(fogcal_${name} STATIC ${sources})
  add_library(fogcal::${name} ALIAS fogcal_${name})
  target_include_directories(fogcal_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:include>)
  target_compile_features(fogcal_${name} PUBLIC cxx_std_20)
  target_link_libraries(fogcal_${name} PUBLIC ${ARG_PUBLIC_DEPS}
                        PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:fogcal_warnings>)
  set_target_properties(fogcal_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  set(FOGCAL_MODULES ${FOGCAL_MODULES} fogcal_${name} PARENT_SCOPE)
endfunction()

fogcal_add_module(core PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE_DEPS fmt::fmt)
fogcal_add_module(noise PUBLIC_DEPS fogcal_core PRIVATE_DEPS fmt::fmt)
fogcal_add_module(model PUBLIC_DEPS fogcal_core nlohmann_json::nlohmann_json PRIVATE_DEPS fmt::fmt)
fogcal_add_module(io PUBLIC_DEPS fogcal_model PRIVATE_DEPS fmt::fmt)
fogcal_add_module(sim PUBLIC_DEPS fogcal_model fogcal_io PRIVATE_DEPS fmt::fmt)
fogcal_add_module(optim PUBLIC_DEPS fogcal_core PRIVATE_DEPS Pagmo::pagmo Ceres::ceres fmt::fmt TBB::tbb)
fogcal_add_module(nav PUBLIC_DEPS fogcal_model fogcal_io fogcal_sim PRIVATE_DEPS fmt::fmt TBB::tbb)
fogcal_add_module(calib PUBLIC_DEPS fogcal_model fogcal_io fogcal_sim fogcal_optim
                  PRIVATE_DEPS Ceres::ceres fmt::fmt TBB::tbb)
fogcal_add_module(report PUBLIC_DEPS fogcal_calib fogcal_nav fogcal_optim PRIVATE_DEPS fmt::fmt TBB::tbb)

add_library(fogcal INTERFACE)
add_library(fogcal::fogcal ALIAS fogcal)
target_link_libraries(fogcal INTERFACE ${FOGCAL_MODULES})

add_subdirectory(apps/fogcal)

if(FOGCAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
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
