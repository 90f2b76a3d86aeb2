// Which numeric platform (Hello.numeric_platform: glibc, maths variant, probe; see
// docs/determinism.md) the master's workers must share, so that every score of a job is
// bit-identical whichever worker ran it. The first worker that names a platform pins it. The pin
// is kept in the job store and holds across a restart while a job is unfinished: a resumed job
// goes on on the platform its journaled results came from. With no unfinished job at start-up
// the saved pin is dropped (the next worker's platform is pinned: a cluster may be upgraded
// between experiments).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "shepherd/service/job_store.h"

namespace shepherd::service {

class NumericPlatformPin {
 public:
  // `store` must outlive the object. Not thread-safe (the master's loop owns it).
  explicit NumericPlatformPin(JobStore& store) : store_(store) {}

  // At start-up, after the jobs were restored, with the number of unfinished jobs: keeps the
  // saved pin if there are any, else drops it. Error: the store cannot be read or written.
  absl::Status Restore(std::int64_t unfinished_jobs);
  // Nullopt if a worker of `platform` may join (pinning and saving it when none is pinned; a
  // failed save is logged and the pin then holds for this process only); else the refusal's
  // one-line message. An empty platform (a worker that does not name one) always joins.
  std::optional<std::string> Refusal(const std::string& platform);
  // The pinned platform; empty: none yet.
  const std::string& pinned() const { return pinned_; }

 private:
  JobStore& store_;
  std::string pinned_;
};

}  // namespace shepherd::service
