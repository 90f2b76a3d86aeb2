# shepherd_job: the vocabulary on protobuf messages that the master, the worker and the client
# side share: job files (parse, load, validate), the text-format parser of every hand-written
# file (job and experiment files), and proto -> simulation settings. Links
# protobuf, never Box2D or SQLite (the simulator itself links shepherd_common only).
shepherd_library(shepherd_job
  SOURCES src/job_spec.cc src/settings_proto.cc src/text_format.cc src/utf8_fields.cc
  PUBLIC_LIBS shepherd_proto shepherd_common absl::status absl::statusor absl::strings)
