// The master's status events (docs/status-socket.md): what is published under which topic,
// stamped with the wall-clock time. The bytes leave through a sink (the transport's PUB
// socket); events are advisory, a sink may drop them.
#pragma once

#include <functional>
#include <string>

#include "shepherd/common/clock.h"
#include "shepherd/protocol.pb.h"

namespace shepherd::service {

class StatusPublisher {
 public:
  using Sink = std::function<void(const std::string& topic, const std::string& payload)>;
  StatusPublisher(Sink sink, const Clock& clock) : sink_(std::move(sink)), clock_(clock) {}

  // "job.ID.KIND" (KIND: "state" or "progress") with the job's status, without its spec
  // (large and constant: clients ask for it with `status`).
  void Job(const proto::JobStatus& status, const char* kind);
  void WorkerJoined(const proto::WorkerInfo& info);  // "worker.joined"
  void WorkerLeft(const proto::WorkerInfo& info);    // "worker.left"
  // "master", once a second.
  void Master(int workers, int running_jobs, const std::string& listen_endpoint);

 private:
  void Publish(const std::string& topic, const proto::StatusEvent& event);

  Sink sink_;
  const Clock& clock_;
};

}  // namespace shepherd::service
