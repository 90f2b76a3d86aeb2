# Test code of the engines, apart from shepherd_engine: linked by tests/ and bench/ only.
# shepherd_engine_testing: engine_bench's job, instant results and task digest (task_digest.h).
add_library(shepherd_engine_testing INTERFACE)
target_include_directories(shepherd_engine_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(shepherd_engine_testing INTERFACE shepherd_engine shepherd_job shepherd_common)
