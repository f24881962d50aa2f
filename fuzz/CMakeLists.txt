# libFuzzer harnesses, one per input format: fuzz/<name>_fuzz.cpp -> bin/fuzz_<name>.
# Built only with FOGCAL_FUZZ (Clang); `fogcal_fuzzers` builds all of them and only the library
# modules they link. Corpora: fuzz/corpus/<name>/, dictionaries: fuzz/dict/ (see fuzz/README.md).
file(GLOB FOGCAL_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
add_custom_target(fogcal_fuzzers)
foreach(source IN LISTS FOGCAL_FUZZ_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${name})
  add_executable(fuzz_${name} ${source})
  # The scenario and prior readers live in calib, the coefficient sets in judge; every other
  # reader in io, model, noise or sim.
  if(name MATCHES "^(mcs_scenario|prior)$")
    set(libs fogcal_calib)
  elseif(name STREQUAL "coefficient_set")
    set(libs fogcal_judge)
  else()
    set(libs fogcal_io fogcal_sim fogcal_noise fogcal_model)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE ${libs} fogcal_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fogcal_fuzzers fuzz_${name})
endforeach()

# The planted self-test harness of fuzz/run.sh (fuzz/selftest/run_test.sh, `make fuzz-smoke`).
add_executable(fuzz_selftest_planted ${CMAKE_CURRENT_SOURCE_DIR}/selftest/planted_fuzz.cpp)
target_link_libraries(fuzz_selftest_planted PRIVATE fogcal_core fogcal_warnings)
target_link_options(fuzz_selftest_planted PRIVATE -fsanitize=fuzzer)
target_compile_options(fuzz_selftest_planted PRIVATE -fsanitize=fuzzer)
add_dependencies(fogcal_fuzzers fuzz_selftest_planted)
