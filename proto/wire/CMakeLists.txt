# shepherd_wire: the protocol as both sides speak it: envelope framing and decoding, the
# protocol version, message caps, and which role may send which message (one table). Shared by
# the master, the worker and the client library, owned by none (as the zguide's mdp.h).
shepherd_library(shepherd_wire
  SOURCES src/wire.cc
  PUBLIC_LIBS shepherd_proto absl::status absl::statusor absl::strings)
