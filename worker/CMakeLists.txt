# Worker side: the control interface, the simulator, the controllers, the evaluator, and the
# worker process.
add_subdirectory(control_interface)
add_subdirectory(sim)
add_subdirectory(sim/testing)  # test code: shepherd_sim_testing
add_subdirectory(control)
add_subdirectory(eval)
add_subdirectory(process)
add_subdirectory(process/testing)  # test code: shepherd_worker_testing, shepherd-worker-emulator
add_executable(shepherd-worker main.cc)
target_link_libraries(shepherd-worker PRIVATE shepherd_worker_lib shepherd_command_line)
shepherd_defaults(shepherd-worker)
