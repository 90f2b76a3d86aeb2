// Who may do what at the master: the name a peer is known by (its CURVE key name, else its
// address), what its key's role lets it send (the protocol's table of senders, wire.h), whose
// jobs a client key may cancel, and the job limits per client and per master. Each check
// returns the reply that refuses (ERROR_PERMISSION_DENIED or ERROR_RESOURCE_EXHAUSTED), or
// nothing when the peer may go on.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "shepherd/protocol.pb.h"
#include "shepherd/service/job_store.h"
#include "shepherd/service/master_options.h"
#include "src/peer_log.h"
#include "zmq.hpp"

namespace shepherd::service {

// Who sent `frame` (a received payload frame: libzmq 4.3 attaches no metadata to the
// routing-identity frame of a message that zmq_poll prefetched), for per-client limits: the
// CURVE key name the ZAP handler set as User-Id; else the peer's IP address (a client cannot
// choose it, unlike its routing identity); over ipc the connecting user ("localhost:UID:GID",
// libzmq's address without the pid); over inproc `routing_id`, in hex.
std::string PeerName(const zmq::message_t& frame, const std::string& routing_id);
// The CURVE role of the key that sent `frame` (kRoleProperty: "worker", "client", "any");
// "" without CURVE.
std::string PeerRoleOf(const zmq::message_t& frame);


class AccessPolicy {
 public:
  // `store` (job owners) and `log` must outlive the policy.
  AccessPolicy(const MasterOptions& options, JobStore& store, PeerLog& log)
      : options_(options), store_(store), log_(log) {}

  // Refuses a message the key's `role` may not send: a client message from a worker key, a
  // worker message from a client key ("" or "any" may send anything).
  std::optional<proto::Envelope> RoleRefusal(const std::string& role, const std::string& peer,
                                             const proto::Envelope& e);
  // Refuses a cancel of a job another peer submitted, from a client key.
  std::optional<proto::Envelope> CancelRefusal(const std::string& role, const std::string& peer,
                                               std::uint64_t job_id, std::uint64_t rid);
  // Refuses a job of `owner` that would break a job limit; `open` and `open_of_owner` count
  // the unfinished jobs of the master and of the owner.
  std::optional<proto::Envelope> JobLimitRefusal(const proto::JobSpec& spec,
                                                 const std::string& owner, std::int64_t open,
                                                 std::int64_t open_of_owner, std::uint64_t rid);
  // The submits refused over a limit since the last call.
  std::int64_t TakeRefusedSubmits();

 private:
  const MasterOptions& options_;
  JobStore& store_;
  PeerLog& log_;
  std::int64_t refused_submits_ = 0;
};

}  // namespace shepherd::service
