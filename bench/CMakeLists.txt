find_package(benchmark REQUIRED)
file(GLOB FOGCAL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS FOGCAL_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # A bench named after a self-contained module links only that module, so that it builds
  # without the rest of the tree.
  if(name STREQUAL "noise_bench")
    target_link_libraries(${name} PRIVATE fogcal::noise benchmark::benchmark_main fogcal_warnings)
  else()
    target_link_libraries(${name} PRIVATE fogcal::fogcal benchmark::benchmark_main fogcal_warnings)
  endif()
endforeach()
