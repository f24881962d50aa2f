# Benchmarks are not part of `all` (nor of `make test`): `make bench` builds the target
# fogcal_benchmarks and runs bench/run.sh.
find_package(benchmark REQUIRED)
add_custom_target(fogcal_benchmarks)
file(GLOB FOGCAL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS FOGCAL_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} EXCLUDE_FROM_ALL ${src})
  target_link_libraries(${name} PRIVATE fogcal::fogcal benchmark::benchmark_main fogcal_warnings)
  add_dependencies(fogcal_benchmarks ${name})
endforeach()
