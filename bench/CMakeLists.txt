# Benchmarks: their own targets, never run by ctest. See docs/performance.md.
# sim_bench: the simulator's episode cost against bare Box2D (docs/performance.md).
add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE benchmark::benchmark shepherd_sim shepherd_control
                      shepherd_eval shepherd_common)
shepherd_defaults(sim_bench)

# master_bench: the service's overhead, scaling and throughput with real processes.
add_executable(master_bench master_bench.cc)
target_link_libraries(master_bench PRIVATE benchmark::benchmark shepherd_service shepherd_engine
                      shepherd_eval shepherd_common)
shepherd_defaults(master_bench)

# synthetic_target: noisy synthetic tuning problems with irace's target-runner convention, for
# comparing `shepherd tune` with irace (bench/synthetic/, docs/engines.md).
add_executable(synthetic_target synthetic_target.cc)
target_link_libraries(synthetic_target PRIVATE shepherd_common)
shepherd_defaults(synthetic_target)
