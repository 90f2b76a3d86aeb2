# shepherd_irace: irace 3.5's language, one concept a file: a configuration (configuration.h),
# a parameter (parameter.h), the parameter space and its operations (parameter_space.h,
# parameter_space.cc), the parameters file (parameters_file.cc), the expressions of conditions
# and dependent domains (value.h, condition.h, condition_parser.h; public face expression.h),
# the forbidden configurations (forbidden.h) and how irace writes and reads numbers and words
# (irace_text.h). No protobuf, no ZeroMQ: the engine samples spaces with it and the controllers
# read Pistacchio's configurations with it.
shepherd_library(shepherd_irace
  SOURCES src/configuration.cc src/parameter_space.cc src/parameters_file.cc src/irace_text.cc
          src/condition.cc src/condition_parser.cc src/expression.cc src/forbidden.cc
  PUBLIC_LIBS absl::status absl::statusor absl::strings)
