# libFuzzer harnesses (docs/fuzzing.md), configured only with -DSHEPHERD_FUZZ=ON and clang.
# The top-level CMakeLists compiles every library with -fsanitize=fuzzer-no-link,address,
# undefined; the harnesses add libFuzzer's main here. Run them with scripts/fuzz.sh.
function(shepherd_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  shepherd_defaults(${name})
endfunction()

shepherd_fuzzer(fsm_string_fuzzer shepherd_control absl::strings)
shepherd_fuzzer(genome_fuzzer shepherd_control)
shepherd_fuzzer(parameter_space_fuzzer shepherd_irace)
shepherd_fuzzer(job_file_fuzzer shepherd_engine shepherd_job protobuf::libprotobuf absl::strings)
shepherd_fuzzer(master_frame_fuzzer shepherd_service shepherd_wire cppzmq spdlog::spdlog)

add_custom_target(shepherd_fuzzers DEPENDS fsm_string_fuzzer genome_fuzzer
  parameter_space_fuzzer job_file_fuzzer master_frame_fuzzer)
