# Deployment tests: the Slurm batch scripts on a throw-away local Slurm cluster.
# Label "slurm" so they can be run apart: ctest -L slurm.
add_test(NAME deploy_slurm_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(deploy_slurm_test PROPERTIES
  LABELS "slurm;e2e;slow" TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# The experiment recipe (deploy/slurm/experiment): master, workers and client as Slurm jobs,
# each killed and requeued during the run; the folder must equal a --local run's.
add_test(NAME deploy_slurm_experiment_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_experiment_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(deploy_slurm_experiment_test PROPERTIES
  LABELS "slurm;e2e;slow" TIMEOUT 600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
