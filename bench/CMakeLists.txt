# Benchmarks: their own targets, never run by ctest. See docs/performance.md.
# synthetic_target is also a prerequisite of a test (tests/e2e/tune_cli_test.cc): it is built
# whenever the tests or the benchmarks are (the top-level CMakeLists adds this folder for both).

# synthetic_target: noisy synthetic tuning problems with irace's target-runner convention, for
# comparing `shepherd tune` with irace (bench/synthetic/, docs/engines.md).
add_executable(synthetic_target synthetic_target.cc)
target_link_libraries(synthetic_target PRIVATE shepherd_common)
shepherd_defaults(synthetic_target)

if(NOT SHEPHERD_BUILD_BENCH)
  return()
endif()

# sim_bench: the simulator's episode cost against bare Box2D (docs/performance.md).
add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE benchmark::benchmark shepherd_sim shepherd_sim_testing
                      shepherd_control shepherd_eval shepherd_common)
target_compile_definitions(sim_bench PRIVATE
                           SHEPHERD_DESIGNS_DIR="${PROJECT_SOURCE_DIR}/docs/results/large/designs")
shepherd_defaults(sim_bench)

# design_bench: the designs experiments run (docs/results/large/designs), one episode each,
# CPU by method and the scores (docs/performance.md, bench/designs_vs_box2d.py).
add_executable(design_bench design_bench.cc)
target_link_libraries(design_bench PRIVATE shepherd_eval shepherd_common)
target_compile_definitions(design_bench PRIVATE
                           SHEPHERD_DESIGNS_DIR="${PROJECT_SOURCE_DIR}/docs/results/large/designs")
shepherd_defaults(design_bench)

# master_bench: the service's overhead, scaling and throughput with real processes
# (shepherd-master-testing for the synthetic engine).
add_executable(master_bench master_bench.cc)
target_link_libraries(master_bench PRIVATE benchmark::benchmark shepherd_service shepherd_client
                      shepherd_engine shepherd_eval shepherd_common)  # eval: the overhead's direct runs
add_dependencies(master_bench shepherd-master shepherd-master-testing shepherd-worker
                 shepherd-worker-emulator)
shepherd_defaults(master_bench)

# engine_bench: the longest single engine call for one job, in-process (docs/service.md, bounded
# work per request).
add_executable(engine_bench engine_bench.cc)
target_link_libraries(engine_bench PRIVATE shepherd_engine shepherd_engine_testing shepherd_common)
shepherd_defaults(engine_bench)
