// One received ROUTER message, from frames to handler: framing and decoding (a reply names
// what is wrong), the access checks, then the master's one table of routes — which handler a
// message goes to and whether it needs a worker that said Hello. Who may send each message is
// the protocol's table (SenderToMaster, wire.h); a message without a route (what only the
// master sends) is answered ERROR_MALFORMED.
#pragma once

#include <string>
#include <vector>

#include "shepherd/common/clock.h"
#include "shepherd/protocol.pb.h"
#include "src/access_policy.h"
#include "src/peer_log.h"
#include "src/request_handlers.h"
#include "src/transport.h"
#include "src/worker_handlers.h"
#include "src/worker_registry.h"
#include "zmq.hpp"

namespace shepherd::service {

class MessageRouter {
 public:
  // Every reference must outlive the object.
  MessageRouter(const Clock& clock, Transport& transport, PeerLog& log, AccessPolicy& access,
                WorkerRegistry& workers, WorkerHandlers& worker_handlers,
                RequestHandlers& requests)
      : clock_(clock), transport_(transport), log_(log), access_(access), workers_(workers),
        worker_handlers_(worker_handlers), requests_(requests) {}

  // Handles one message received on the ROUTER (`parts`: the identity frame first). A message
  // from a registered worker counts as hearing from it.
  void Handle(const std::vector<zmq::message_t>& parts);

  // Whether the master routes `body` (for the test that the table and wire.h agree).
  static bool Routes(proto::Envelope::BodyCase body);

 private:
  struct Call {
    const std::string& identity;
    const std::string& peer;
    const std::string& role;
    bool req_style;
    const proto::Envelope& e;
    Worker* worker;  // the sender's registration, or nullptr
  };
  struct Route {
    proto::Envelope::BodyCase body;
    bool needs_worker;  // from a registered worker only: ERROR_UNKNOWN_WORKER otherwise
    void (*handle)(MessageRouter& router, const Call& call);
  };
  static const Route kRoutes[];

  void Reply(const Call& call, const proto::Envelope& reply) {
    transport_.Send(call.identity, call.req_style, reply);
  }

  const Clock& clock_;
  Transport& transport_;
  PeerLog& log_;
  AccessPolicy& access_;
  WorkerRegistry& workers_;
  WorkerHandlers& worker_handlers_;
  RequestHandlers& requests_;
};

}  // namespace shepherd::service
