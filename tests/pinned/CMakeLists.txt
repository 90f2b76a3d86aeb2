# Pinned results: exact scores of a few episodes and the engines' task digests
# (pinned_results.txt; re-record with SHEPHERD_REPIN=1, see the file).
shepherd_test(pinned_results_test
  SOURCES pinned_results_test.cc
  LIBS shepherd_eval shepherd_control shepherd_engine shepherd_engine_testing shepherd_common)
target_compile_definitions(pinned_results_test PRIVATE
                           SHEPHERD_PINNED_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
