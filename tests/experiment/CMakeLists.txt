# The experiment protocol, its results folder, the report and the replay viewer.
find_package(ZLIB REQUIRED)
set(SHEPHERD_EXPERIMENT_TEST_LIBS shepherd_experiment shepherd_report shepherd_replay shepherd_eval
    shepherd_control shepherd_sim shepherd_test_support)
shepherd_test(experiment_statistics_test SOURCES statistics_test.cc LIBS ${SHEPHERD_EXPERIMENT_TEST_LIBS})
shepherd_test(experiment_report_test SOURCES report_test.cc LIBS ${SHEPHERD_EXPERIMENT_TEST_LIBS})
shepherd_test(experiment_figure_test SOURCES figure_test.cc
  LIBS ${SHEPHERD_EXPERIMENT_TEST_LIBS} PkgConfig::CAIRO)
shepherd_test(experiment_replay_test SOURCES replay_test.cc LIBS ${SHEPHERD_EXPERIMENT_TEST_LIBS})
shepherd_test(experiment_resume_test SOURCES resume_test.cc LIBS ${SHEPHERD_EXPERIMENT_TEST_LIBS})
shepherd_test(experiment_protocol_test SOURCES protocol_test.cc LIBS ${SHEPHERD_EXPERIMENT_TEST_LIBS}
  LABELS slow TIMEOUT 900)
shepherd_test(experiment_browser_test SOURCES browser_test.cc
  LIBS ${SHEPHERD_EXPERIMENT_TEST_LIBS} ZLIB::ZLIB LABELS slow TIMEOUT 300)
shepherd_test_needs(experiment_browser_test CHROMIUM)
shepherd_test(experiment_master_test SOURCES master_test.cc LIBS ${SHEPHERD_EXPERIMENT_TEST_LIBS} shepherd_client
  LABELS "slow;e2e" TIMEOUT 300)
add_dependencies(experiment_master_test shepherd-master shepherd-worker)
shepherd_test(experiment_cli_test SOURCES cli_test.cc LIBS ${SHEPHERD_EXPERIMENT_TEST_LIBS})
add_dependencies(experiment_cli_test shepherd)
shepherd_test(experiment_sweep_test SOURCES sweep_test.cc LIBS ${SHEPHERD_EXPERIMENT_TEST_LIBS})
