# Benchmarks: their own targets, never run by ctest. See docs/performance.md.
file(GLOB SHEPHERD_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(src ${SHEPHERD_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE benchmark::benchmark shepherd_common)
  foreach(lib shepherd_sim shepherd_control shepherd_eval shepherd_engine shepherd_service)
    if(TARGET ${lib})
      target_link_libraries(${name} PRIVATE ${lib})
    endif()
  endforeach()
  shepherd_defaults(${name})
endforeach()

# synthetic_target: noisy synthetic tuning problems with irace's target-runner convention, for
# comparing `shepherd tune` with irace (bench/synthetic/, docs/engines.md).
add_executable(synthetic_target synthetic_target.cc)
target_link_libraries(synthetic_target PRIVATE shepherd_common)
shepherd_defaults(synthetic_target)
