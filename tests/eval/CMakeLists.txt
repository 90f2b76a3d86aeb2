shepherd_test(eval_test
  SOURCES evaluate_test.cc
  LIBS shepherd_eval)
