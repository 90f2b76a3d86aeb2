#include "src/status_publisher.h"

#include "absl/strings/str_cat.h"

namespace shepherd::service {

void StatusPublisher::Publish(const std::string& topic, const proto::StatusEvent& event) {
  proto::StatusEvent e = event;
  e.set_unix_ms(clock_.UnixMillis());
  sink_(topic, e.SerializeAsString());
}

void StatusPublisher::Job(const proto::JobStatus& status, const char* kind) {
  proto::StatusEvent event;
  *event.mutable_job() = status;
  event.mutable_job()->clear_spec();
  Publish(absl::StrCat("job.", status.job_id(), ".", kind), event);
}

void StatusPublisher::WorkerJoined(const proto::WorkerInfo& info) {
  proto::StatusEvent event;
  *event.mutable_worker_joined() = info;
  Publish("worker.joined", event);
}

void StatusPublisher::WorkerLeft(const proto::WorkerInfo& info) {
  proto::StatusEvent event;
  *event.mutable_worker_left() = info;
  Publish("worker.left", event);
}

void StatusPublisher::Master(int workers, int running_jobs, const std::string& listen_endpoint) {
  proto::StatusEvent event;
  event.mutable_master()->set_workers(workers);
  event.mutable_master()->set_running_jobs(running_jobs);
  event.mutable_master()->set_listen_endpoint(listen_endpoint);
  Publish("master", event);
}

}  // namespace shepherd::service
