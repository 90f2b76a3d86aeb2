#include "src/access_policy.h"

#include <algorithm>

#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "shepherd/engine/engine.h"
#include "shepherd/engine/job_config.h"
#include "shepherd/wire/wire.h"
#include "spdlog/spdlog.h"
#include "src/server_security.h"

namespace shepherd::service {
namespace {

// The property `name` of a received message, or "" when it has none (inproc, no ZAP).
std::string MessageProperty(const zmq::message_t& frame, const char* name) {
  // zmq_msg_gets reads the message's metadata only (cppzmq's gets() is not const).
  const char* value = zmq_msg_gets(const_cast<zmq_msg_t*>(frame.handle()), name);
  return value ? std::string(value) : std::string();
}

}  // namespace

std::string PeerName(const zmq::message_t& frame, const std::string& routing_id) {
  std::string user = MessageProperty(frame, "User-Id");
  if (!user.empty()) return user;
  std::string address = MessageProperty(frame, "Peer-Address");
  if (address.rfind("localhost:", 0) == 0 && std::count(address.begin(), address.end(), ':') == 3) {
    address.resize(address.rfind(':'));  // ipc: "localhost:uid:gid:pid"
  }
  if (!address.empty()) return address;
  return absl::StrCat("id:", absl::BytesToHexString(routing_id));
}

std::string PeerRoleOf(const zmq::message_t& frame) {
  return MessageProperty(frame, kRoleProperty);
}

std::optional<proto::Envelope> AccessPolicy::RoleRefusal(const std::string& role,
                                                         const std::string& peer,
                                                         const proto::Envelope& e) {
  const wire::Sender sender = wire::SenderToMaster(e.body_case());
  std::string why;
  if (role == PeerRoleName(PeerRole::kWorker) && sender == wire::Sender::kClient) {
    why = absl::StrCat("'", peer, "' is a worker key (workers/", peer,
                       ".pub): it may not act as a client; use a key in clients/ or at the top "
                       "of the allowed folder");
  } else if (role == PeerRoleName(PeerRole::kClient) && sender == wire::Sender::kWorker) {
    why = absl::StrCat("'", peer, "' is a client key (clients/", peer,
                       ".pub): it may not run as a worker; use a key in workers/ or at the top "
                       "of the allowed folder");
  } else {
    return std::nullopt;
  }
  if (log_.Allowed()) spdlog::warn("master: refused a request: {}", why);
  return wire::MakeError(proto::ERROR_PERMISSION_DENIED, why, e.request_id());
}

std::optional<proto::Envelope> AccessPolicy::CancelRefusal(const std::string& role,
                                                           const std::string& peer,
                                                           std::uint64_t job_id,
                                                           std::uint64_t rid) {
  if (role != PeerRoleName(PeerRole::kClient)) return std::nullopt;
  auto row = store_.GetJob(job_id);
  if (!row.ok() || row->owner() == peer) return std::nullopt;  // unknown: the cancel says so
  const std::string why =
      absl::StrCat("job ", job_id, " belongs to '", row->owner(), "'; '", peer,
                   "' is a client key (clients/", peer,
                   ".pub) and cancels only its own jobs (keys at the top of the allowed folder "
                   "cancel any)");
  if (log_.Allowed()) spdlog::warn("master: refused a cancel: {}", why);
  return wire::MakeError(proto::ERROR_PERMISSION_DENIED, why, rid);
}

std::optional<proto::Envelope> AccessPolicy::JobLimitRefusal(const proto::JobSpec& spec,
                                                             const std::string& owner,
                                                             std::int64_t open,
                                                             std::int64_t open_of_owner,
                                                             std::uint64_t rid) {
  std::string why;
  if (options_.max_open_jobs_per_client > 0 && open_of_owner >= options_.max_open_jobs_per_client) {
    why = absl::StrCat("client ", owner, " has ", open_of_owner,
                       " open jobs, the limit per client (--max-open-jobs-per-client ",
                       options_.max_open_jobs_per_client,
                       "); cancel one or wait for one to finish");
  } else if (options_.max_open_jobs > 0 && open >= options_.max_open_jobs) {
    why = absl::StrCat("the master has ", open, " open jobs, its limit (--max-open-jobs ",
                       options_.max_open_jobs, "); try again when one has finished");
  } else if (options_.max_evaluations_per_job > 0) {
    const std::int64_t step = engine::EvaluationsPerStep(engine::EngineConfigForJob(spec));
    if (step > options_.max_evaluations_per_job) {
      why = absl::StrCat("one step of this job's engine holds up to ", step,
                         " evaluations, more than a job may hold in the master "
                         "(--max-evaluations-per-job ",
                         options_.max_evaluations_per_job,
                         "); use a smaller population, seeds_per_generation, "
                         "max_configurations or first_test");
    }
  }
  if (why.empty()) return std::nullopt;
  ++refused_submits_;
  spdlog::debug("master: refused a job from {}: {}", owner, why);
  return wire::MakeError(proto::ERROR_RESOURCE_EXHAUSTED, absl::StrCat("limit reached: ", why), rid);
}

std::int64_t AccessPolicy::TakeRefusedSubmits() {
  const std::int64_t n = refused_submits_;
  refused_submits_ = 0;
  return n;
}

}  // namespace shepherd::service
