shepherd_test(eval_test
  SOURCES evaluate_test.cc
  LIBS shepherd_eval)
shepherd_test(eval_irace_e2e_test
  SOURCES irace_e2e_test.cc
  LIBS shepherd_eval
  LABELS "slow;e2e"
  TIMEOUT 300)
