#include "shepherd/client/status_watch.h"

#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "zmq.hpp"
#include "zmq_addon.hpp"

namespace shepherd::client {

struct StatusWatch::Socket {
  zmq::context_t context{1};
  zmq::socket_t sub{context, zmq::socket_type::sub};
};

StatusWatch::StatusWatch(std::unique_ptr<Socket> socket) : socket_(std::move(socket)) {}

StatusWatch::~StatusWatch() = default;

absl::StatusOr<std::unique_ptr<StatusWatch>> StatusWatch::Open(Client& client,
                                                               std::uint64_t job_id) {
  auto endpoint = client.StatusEndpoint();
  if (!endpoint.ok()) return endpoint.status();
  auto socket = std::make_unique<Socket>();
  try {
    socket->sub.set(zmq::sockopt::linger, 0);
    if (absl::Status st = shepherd::ApplyCurveClient(socket->sub.handle(), client.curve());
        !st.ok()) {
      return st;
    }
    // The master's topics are "job.<id>.progress" and "job.<id>.state" (status.proto): the
    // trailing dot keeps job 1 from matching job 12.
    socket->sub.set(zmq::sockopt::subscribe,
                    job_id ? absl::StrCat("job.", job_id, ".") : std::string("job."));
    socket->sub.connect(*endpoint);
  } catch (const zmq::error_t& e) {
    return absl::UnavailableError(
        absl::StrCat("cannot subscribe to the master's status at ", *endpoint, ": ", e.what()));
  }
  return std::unique_ptr<StatusWatch>(new StatusWatch(std::move(socket)));
}

absl::StatusOr<std::optional<proto::JobStatus>> StatusWatch::Next(
    std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  try {
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      zmq::pollitem_t items[] = {{socket_->sub.handle(), 0, ZMQ_POLLIN, 0}};
      zmq::poll(items, 1, left);
      if (!(items[0].revents & ZMQ_POLLIN)) continue;
      std::vector<zmq::message_t> parts;
      if (!zmq::recv_multipart(socket_->sub, std::back_inserter(parts),
                               zmq::recv_flags::dontwait) ||
          parts.size() != 2) {
        continue;
      }
      proto::StatusEvent event;
      if (!event.ParseFromArray(parts[1].data(), static_cast<int>(parts[1].size())) ||
          !event.has_job()) {
        continue;
      }
      return std::move(*event.mutable_job());
    }
  } catch (const zmq::error_t& e) {
    return absl::UnavailableError(absl::StrCat("the master's status socket failed: ", e.what()));
  }
}

}  // namespace shepherd::client
