# shepherd_job: the vocabulary on protobuf messages that the master, the worker and the client
# side share: job files (parse, load, validate), scenario files and their rules, the text-format
# parser of every hand-written file (job, experiment and scenario files), and proto ->
# simulation settings. Links protobuf, never Box2D or SQLite (the simulator itself links
# shepherd_common only). The paper's nine scenarios (configs/scenarios/) are compiled in.
set(SHEPHERD_PAPER_SCENARIOS "")
foreach(mission aggregation dispersion herding)
  foreach(sheep c1 c2 c3)
    set(file ${PROJECT_SOURCE_DIR}/configs/scenarios/${mission}-${sheep}.txtpb)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
    file(READ ${file} text)
    string(APPEND SHEPHERD_PAPER_SCENARIOS
           "    {\"${mission}-${sheep}\", R\"scenario_txt(${text})scenario_txt\"},\n")
  endforeach()
endforeach()
configure_file(src/paper_scenarios.cc.in ${CMAKE_CURRENT_BINARY_DIR}/paper_scenarios.cc @ONLY)

shepherd_library(shepherd_job
  SOURCES src/job_spec.cc src/scenario_spec.cc src/settings_proto.cc src/text_format.cc
          src/utf8_fields.cc ${CMAKE_CURRENT_BINARY_DIR}/paper_scenarios.cc
  PUBLIC_LIBS shepherd_proto shepherd_common absl::status absl::statusor absl::strings
  PRIVATE_LIBS absl::str_format)
