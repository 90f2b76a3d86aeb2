shepherd_test(irace_language_test
  SOURCES parameter_space_test.cc number_text_test.cc forbidden_test.cc
  LIBS shepherd_irace shepherd_common shepherd_test_support)
