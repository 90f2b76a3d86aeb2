// The master's claim on its state directory, and the marks that tell a lost store from a new
// one (docs/service.md "The state directory"):
//   master.lock     flock'ed for the master's life; holds "pid PID host HOST" of the holder.
//   state.id        written when the first job is stored: the directory held jobs once.
//   master.running  "pid P session N" while a master runs; left behind by an unclean stop. The
//                   store commits N at the master's start: a store without it lost its WAL.
// Not thread-safe: the master's thread owns it.
#pragma once

#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace shepherd::service {

class JobStore;

class StateDir {
 public:
  // Creates `dir` (and dir/results), takes its lock and checks that the store in it was not
  // lost: a directory that held jobs whose jobs.db is missing or empty, or whose master stopped
  // uncleanly and whose jobs.db-wal is missing, is refused unless `accept_empty_state` (then a
  // warning is logged). Errors: FailedPrecondition naming the lock's holder; DataLoss naming
  // what is missing; Unavailable if the directory or lock cannot be used.
  static absl::StatusOr<std::unique_ptr<StateDir>> Claim(const std::string& dir,
                                                         bool accept_empty_state);
  ~StateDir();  // releases the lock
  StateDir(const StateDir&) = delete;
  StateDir& operator=(const StateDir&) = delete;

  std::string db_path() const;
  // The store is open: a directory marked as having held jobs whose store holds none, or
  // lacks the session of a master that stopped uncleanly (its write-ahead log was lost), is
  // refused like a missing one (unless accepted); begins a session (kept in master.running
  // until MarkCleanStop) and marks the directory as holding jobs if it does.
  absl::Status StoreOpened(JobStore& store);
  // A job was stored: the directory is marked (once) as having held jobs.
  void JobStored();
  // Call after the store was closed: the next master sees a clean stop.
  void MarkCleanStop();

 private:
  StateDir(std::string dir, int lock_fd, bool accept_empty_state)
      : dir_(std::move(dir)), lock_fd_(lock_fd), accept_empty_state_(accept_empty_state) {}
  std::string Path(const char* name) const;

  std::string dir_;
  int lock_fd_;
  bool accept_empty_state_;
  bool marked_ = false;
  long long unclean_session_ = 0;  // of a master that left master.running behind
  bool wal_was_missing_ = false;
};

}  // namespace shepherd::service
