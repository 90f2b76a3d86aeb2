// A client of the master (the CLI's commands and tests): one request, one reply, with a
// timeout, over a DEALER socket.
// Not thread-safe: one thread uses a Client.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "shepherd/protocol.pb.h"

namespace shepherd::service {

class Client {
 public:
  Client(std::string master_endpoint, int timeout_ms);
  ~Client();

  // Sends `request` (its version and request id are set here) and waits for the reply.
  // Errors: Unavailable "no reply from the master at ADDR within N ms"; the master's Error
  // reply as InvalidArgument / NotFound / FailedPrecondition / ResourceExhausted (a limit of
  // the master) / Internal with its message.
  absl::StatusOr<proto::Envelope> Call(proto::Envelope request);

  const std::string& endpoint() const { return endpoint_; }

 private:
  struct Sockets;
  std::string endpoint_;
  int timeout_ms_;
  std::uint64_t next_request_id_ = 1;
  std::unique_ptr<Sockets> sockets_;
};

// The master's status endpoint as this client can reach it (asks GetMasterInfo).
absl::StatusOr<std::string> StatusEndpoint(Client& client);

}  // namespace shepherd::service
