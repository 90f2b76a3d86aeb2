# Deployment tests: the Slurm batch scripts on a throw-away local Slurm cluster.
# Label "slurm" so they can be run apart: ctest -L slurm.
add_test(NAME deploy_slurm_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(deploy_slurm_test PROPERTIES
  LABELS "slurm;e2e;slow" TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
