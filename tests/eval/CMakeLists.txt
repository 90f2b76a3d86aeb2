shepherd_test(eval_test
  SOURCES evaluate_test.cc scenario_world_test.cc
  LIBS shepherd_eval)
# 1800 full episodes (9 scenarios x 2 controllers x report seeds 1000-1099): about a minute.
shepherd_test(eval_manual_designs_test
  SOURCES manual_designs_test.cc
  LIBS shepherd_eval
  LABELS slow)
shepherd_test(eval_irace_e2e_test
  SOURCES irace_e2e_test.cc
  LIBS shepherd_eval
  LABELS "slow;e2e"
  TIMEOUT 300)
shepherd_test_needs(eval_irace_e2e_test IRACE)
add_dependencies(eval_irace_e2e_test shepherd)  # its target runner runs `shepherd evaluate`
