#include "src/transport.h"

#include <chrono>
#include <iterator>

#include "absl/strings/str_cat.h"
#include "shepherd/wire/wire.h"
#include "spdlog/spdlog.h"
#include "zmq_addon.hpp"

namespace shepherd::service {
namespace {

// Queue bounds of the sockets, in messages per peer (ZeroMQ keeps one pipe per connection).
// Inbound: a peer that sends faster than the master reads is held back by TCP once its pipe
// holds kRouterRcvHwm messages, so a flood costs the master at most kRouterRcvHwm x
// kRouterMaxMessageBytes per connection (the peer's side keeps the rest). Workers buffer
// their own results (their send queue is large), clients wait for each reply.
// Outbound: the ROUTER is ROUTER_MANDATORY, so a send to a peer that does not read (pipe
// full) fails at once instead of queueing; replies to it are dropped and counted, and a
// batch that cannot go to a worker stays in its job's queue. The PUB socket drops events for
// a subscriber kPubSndHwm events behind (status events are advisory; docs/status-socket.md).
constexpr int kRouterRcvHwm = 100;
// Messages a little over the protocol's cap are read and answered with ERROR_TOO_LARGE;
// larger ones make libzmq drop the connection before it allocates them (wire.h).
constexpr std::int64_t kRouterMaxMessageBytes =
    static_cast<std::int64_t>(wire::kMaxMessageBytes) + (1 << 20);
constexpr int kRouterSndHwm = 1000;
constexpr int kPubSndHwm = 10000;
constexpr int kPubRcvHwm = 1000;
// Subscriptions are short topics ("job.12."): a subscriber sending more is disconnected.
constexpr std::int64_t kPubMaxMessageBytes = 4096;

}  // namespace

Inbound Unframe(const std::vector<zmq::message_t>& parts) {
  Inbound in;
  in.identity = parts[0].to_string();
  if (parts.size() == 2) {
    in.well_framed = true;
    in.payload = parts[1].to_string_view();
  } else if (parts.size() == 3 && parts[1].size() == 0) {
    in.well_framed = true;
    in.req_style = true;  // a REQ socket's envelope: [identity][empty][payload]
    in.payload = parts[2].to_string_view();
  }
  return in;
}

Transport::Transport()
    : router_(context_, zmq::socket_type::router), publisher_(context_, zmq::socket_type::pub) {}

Transport::~Transport() = default;

absl::Status Transport::Open(const std::string& listen_endpoint,
                             const std::string& status_endpoint, const CurveServerKeys& curve,
                             const Clock& clock) {
  auto security = ServerSecurity::Start(
      context_, curve,
      {{&router_, listen_endpoint}, {&publisher_, status_endpoint, /*status=*/true}}, clock);
  if (!security.ok()) return security.status();
  security_ = std::move(*security);
  try {
    router_.set(zmq::sockopt::linger, 0);
    router_.set(zmq::sockopt::maxmsgsize, kRouterMaxMessageBytes);
    router_.set(zmq::sockopt::sndhwm, kRouterSndHwm);
    router_.set(zmq::sockopt::rcvhwm, kRouterRcvHwm);
    router_.set(zmq::sockopt::router_mandatory, true);
    router_.bind(listen_endpoint);
    listen_endpoint_ = router_.get(zmq::sockopt::last_endpoint);
  } catch (const zmq::error_t& e) {
    return absl::UnavailableError(
        absl::StrCat("cannot listen on ", listen_endpoint, ": ", e.what()));
  }
  try {
    publisher_.set(zmq::sockopt::linger, 0);
    publisher_.set(zmq::sockopt::sndhwm, kPubSndHwm);
    publisher_.set(zmq::sockopt::rcvhwm, kPubRcvHwm);
    publisher_.set(zmq::sockopt::maxmsgsize, kPubMaxMessageBytes);
    publisher_.bind(status_endpoint);
    status_endpoint_ = publisher_.get(zmq::sockopt::last_endpoint);
  } catch (const zmq::error_t& e) {
    return absl::UnavailableError(
        absl::StrCat("cannot bind status socket ", status_endpoint, ": ", e.what()));
  }
  return absl::OkStatus();
}

absl::StatusOr<bool> Transport::Wait(int timeout_ms) {
  zmq::pollitem_t items[] = {{router_.handle(), 0, ZMQ_POLLIN, 0}};
  try {
    zmq::poll(items, 1, std::chrono::milliseconds(timeout_ms));
  } catch (const zmq::error_t& e) {
    if (e.num() != EINTR) return absl::InternalError(absl::StrCat("poll: ", e.what()));
  }
  return (items[0].revents & ZMQ_POLLIN) != 0;
}

bool Transport::Receive(std::vector<zmq::message_t>& parts) {
  parts.clear();
  zmq::recv_result_t got;
  try {
    got = zmq::recv_multipart(router_, std::back_inserter(parts), zmq::recv_flags::dontwait);
  } catch (const zmq::error_t& e) {
    if (e.num() == EINTR) return false;
    spdlog::warn("master: receive failed: {}", e.what());
    return false;
  }
  return got.has_value();
}

bool Transport::Send(const std::string& identity, bool req_style, const proto::Envelope& e) {
  // Encoded straight into the message ZeroMQ sends (no string, no copy).
  zmq::message_t payload(wire::EncodedSize(e));
  wire::EncodeInto(e, payload.data());
  try {
    // ROUTER_MANDATORY: the identity frame is refused (EAGAIN, or EHOSTUNREACH for a peer that
    // is gone) when the message cannot be queued; once it is accepted, the rest is too.
    if (!router_.send(zmq::buffer(identity),
                      zmq::send_flags::sndmore | zmq::send_flags::dontwait)) {
      ++dropped_replies_;
      spdlog::debug("master: a peer does not read its messages; one dropped");
      return false;
    }
    if (req_style) router_.send(zmq::message_t(), zmq::send_flags::sndmore);
    router_.send(payload, zmq::send_flags::dontwait);
  } catch (const zmq::error_t& err) {
    ++dropped_replies_;
    spdlog::debug("master: send failed: {}", err.what());
    return false;
  }
  return true;
}

void Transport::Publish(const std::string& topic, const std::string& payload) {
  try {
    publisher_.send(zmq::buffer(topic), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
    publisher_.send(zmq::buffer(payload), zmq::send_flags::dontwait);
  } catch (const zmq::error_t& err) {
    spdlog::debug("master: publish failed: {}", err.what());
  }
}

std::int64_t Transport::TakeDroppedReplies() {
  const std::int64_t n = dropped_replies_;
  dropped_replies_ = 0;
  return n;
}

}  // namespace shepherd::service
