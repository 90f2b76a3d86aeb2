#include "src/state_dir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "shepherd/service/job_store.h"
#include "spdlog/spdlog.h"

namespace shepherd::service {
namespace {

namespace fs = std::filesystem;

constexpr const char* kLock = "master.lock";
constexpr const char* kHeldJobs = "state.id";
constexpr const char* kRunning = "master.running";
constexpr const char* kDb = "jobs.db";
constexpr const char* kWal = "jobs.db-wal";
constexpr const char* kAccept = "; start the master with --accept-empty-state to begin anew";

std::string ReadSmall(int fd) {
  char buf[256];
  const ssize_t n = pread(fd, buf, sizeof(buf) - 1, 0);
  std::string s(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// Writes `text` to `path` through a temporary file and a rename (never half a file).
void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out) {
      spdlog::warn("master: cannot write {}", tmp);
      return;
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) spdlog::warn("master: cannot write {}: {}", path, ec.message());
}

}  // namespace

absl::StatusOr<std::unique_ptr<StateDir>> StateDir::Claim(const std::string& dir,
                                                          bool accept_empty_state) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "results", ec);
  if (ec) {
    return absl::UnavailableError(
        absl::StrCat("cannot create state directory ", dir, ": ", ec.message()));
  }
  const std::string lock_path = (fs::path(dir) / kLock).string();
  const int fd = open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    return absl::UnavailableError(
        absl::StrCat("cannot open ", lock_path, ": ", std::strerror(errno)));
  }
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string holder = ReadSmall(fd);
    close(fd);
    if (err == EWOULDBLOCK) {
      return absl::FailedPreconditionError(absl::StrCat(
          "state directory ", dir, " is in use by another master (",
          holder.empty() ? "holder unknown" : holder, ", lock ", lock_path, ")"));
    }
    return absl::UnavailableError(
        absl::StrCat("cannot lock ", lock_path, ": ", std::strerror(err)));
  }
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  const std::string me = absl::StrCat("pid ", getpid(), " host ", host, "\n");
  if (ftruncate(fd, 0) != 0 || pwrite(fd, me.data(), me.size(), 0) < 0) {
    spdlog::warn("master: cannot write the holder into {}", lock_path);
  }
  std::unique_ptr<StateDir> state(new StateDir(dir, fd, accept_empty_state));
  {
    // "pid P session N" of a master that did not stop cleanly.
    std::ifstream running(state->Path(kRunning));
    std::string word;
    while (running >> word) {
      if (word == "session") running >> state->unclean_session_;
    }
    state->wal_was_missing_ = !fs::exists(state->Path(kWal));  // before the store opens
  }

  // A directory that held jobs must still have them.
  if (!fs::exists(state->Path(kHeldJobs))) return state;
  state->marked_ = true;
  std::string lost;
  const fs::path db = state->Path(kDb);
  if (!fs::exists(db)) {
    lost = absl::StrCat("its database ", db.string(), " is missing");
  } else if (fs::file_size(db, ec) == 0 && !ec) {
    lost = absl::StrCat("its database ", db.string(), " is empty (0 bytes)");
  }
  if (lost.empty()) return state;
  if (!accept_empty_state) {
    return absl::DataLossError(
        absl::StrCat("state directory ", dir, " held jobs but ", lost, kAccept));
  }
  spdlog::warn("master: state directory {} held jobs but {}; starting with what is left "
               "(--accept-empty-state)",
               dir, lost);
  return state;
}

StateDir::~StateDir() { close(lock_fd_); }

std::string StateDir::Path(const char* name) const { return (fs::path(dir_) / name).string(); }

std::string StateDir::db_path() const { return Path(kDb); }

absl::Status StateDir::StoreOpened(JobStore& store) {
  auto jobs = store.CountJobs();
  if (!jobs.ok()) return jobs.status();
  auto session = store.Session();
  if (!session.ok()) return session.status();
  std::string lost;
  if (marked_ && *jobs == 0) {
    lost = absl::StrCat("its database ", Path(kDb), " holds none");
  } else if (marked_ && *session < unclean_session_) {
    // The last master committed its session number at its start; an unclean stop keeps it
    // in the write-ahead log, which only a deletion loses.
    lost = absl::StrCat("its last master stopped uncleanly and the store lost what it wrote (",
                        wal_was_missing_ ? "the write-ahead log " : "", Path(kWal),
                        wal_was_missing_ ? " is missing" : " is not that master's", ")");
  }
  if (!lost.empty()) {
    if (!accept_empty_state_) {
      return absl::DataLossError(
          absl::StrCat("state directory ", dir_, " held jobs but ", lost, kAccept));
    }
    spdlog::warn("master: state directory {} held jobs but {}; starting with what is left "
                 "(--accept-empty-state)",
                 dir_, lost);
  }
  auto now = store.BeginSession();
  if (!now.ok()) return now.status();
  WriteFileAtomically(Path(kRunning), absl::StrCat("pid ", getpid(), " session ", *now, "\n"));
  if (*jobs > 0) JobStored();
  return absl::OkStatus();
}

void StateDir::JobStored() {
  if (marked_) return;
  marked_ = true;
  WriteFileAtomically(Path(kHeldJobs),
                      "shepherd state directory: it held jobs (their loss is refused)\n");
}

void StateDir::MarkCleanStop() {
  std::error_code ec;
  fs::remove(Path(kRunning), ec);
}

}  // namespace shepherd::service
