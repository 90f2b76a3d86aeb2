# shepherd_curve: CURVE key files (generate, read, write) and a client's side of CURVE
# (applying keys to a socket, reporting a refused handshake). Used by workers, clients and the
# master's server security. Apart from shepherd_common so that the simulator never links ZeroMQ.
shepherd_library(shepherd_curve
  SOURCES src/curve.cc
  PUBLIC_LIBS absl::status absl::statusor absl::strings
  PRIVATE_LIBS cppzmq)
