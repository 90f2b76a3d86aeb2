// The master's sockets: one ROUTER shared by workers and clients, one PUB for status events,
// CURVE on both (ServerSecurity), and the framing of a ROUTER message. Sends never block: the
// ROUTER is ROUTER_MANDATORY, so a message to a peer that does not read (its pipe is full) or
// is gone is dropped at once and counted, instead of queueing without bound.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "shepherd/common/clock.h"
#include "shepherd/protocol.pb.h"
#include "shepherd/service/master_options.h"
#include "src/server_security.h"
#include "zmq.hpp"

namespace shepherd::service {

// A ROUTER message taken apart: [identity][payload], or a REQ socket's
// [identity][empty][payload].
struct Inbound {
  std::string identity;
  bool req_style = false;     // replies need the empty delimiter frame
  bool well_framed = false;   // false: another number of frames (payload is empty)
  std::string_view payload;   // points into the parts
};
// `parts` must hold at least the identity frame.
Inbound Unframe(const std::vector<zmq::message_t>& parts);

class Transport {
 public:
  Transport();
  ~Transport();

  // Makes both sockets CURVE servers when `curve` is set (started with `clock` for its own
  // timers), sets their bounds and binds them. Errors: Unavailable naming an endpoint that
  // cannot be bound; those of ServerSecurity::Start.
  absl::Status Open(const std::string& listen_endpoint, const std::string& status_endpoint,
                    const CurveServerKeys& curve, const Clock& clock);
  // The endpoints actually bound (a port given as 0 or * resolved).
  const std::string& listen_endpoint() const { return listen_endpoint_; }
  const std::string& status_endpoint() const { return status_endpoint_; }

  // Waits up to `timeout_ms` (a signal wakes it early) for a message on the ROUTER; true if
  // one is waiting. Error: Internal when polling fails otherwise.
  absl::StatusOr<bool> Wait(int timeout_ms);
  // Takes one waiting message into `parts` without blocking; false if none was waiting (or
  // the receive was interrupted or failed, which is logged).
  bool Receive(std::vector<zmq::message_t>& parts);
  // Sends `e` to the peer on `identity`; false (and counted) if it could not be queued.
  bool Send(const std::string& identity, bool req_style, const proto::Envelope& e);
  // Publishes one status event; dropped for a subscriber too far behind.
  void Publish(const std::string& topic, const std::string& payload);
  // The sends that failed since the last call.
  std::int64_t TakeDroppedReplies();

 private:
  zmq::context_t context_;
  // Declared before the sockets so that it outlives them: no handshake without the ZAP handler.
  std::unique_ptr<ServerSecurity> security_;
  zmq::socket_t router_;
  zmq::socket_t publisher_;
  std::string listen_endpoint_;
  std::string status_endpoint_;
  std::int64_t dropped_replies_ = 0;
};

}  // namespace shepherd::service
