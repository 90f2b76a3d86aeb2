# shepherd_client: the client side of the protocol (submit, status, jobs, cancel, result,
# evaluations, workers, the status socket) with typed results, for the `shepherd` commands,
# experiments and tests. It links no SQLite and no engine: only the wire, the protocol and
# common.
shepherd_library(shepherd_client
  SOURCES src/client.cc src/status_watch.cc
  PUBLIC_LIBS shepherd_proto shepherd_common shepherd_wire shepherd_curve cppzmq absl::status absl::statusor
  PRIVATE_LIBS absl::strings)
