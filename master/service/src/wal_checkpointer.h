// The job store's write-ahead log is copied back into the database by a thread of its own,
// not by the thread that commits. SQLite's automatic checkpoint runs inside the commit that
// passes 1 000 log pages, on the master's loop (a tenth of its time at 100 000 results/s, and
// the fsync of the database stalls it); here the committing connection's WAL hook only wakes
// this thread, which runs a PASSIVE checkpoint on a second connection (writers are never
// blocked by it). What is durable, and when, is unchanged: a commit is in the log either way.
#pragma once

#include <sqlite3.h>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace shepherd::service {

class WalCheckpointer {
 public:
  // Checkpoints `path` whenever `writer`'s log holds `pages` pages or more; nullptr (SQLite's
  // automatic checkpoint stays) when the second connection cannot be opened.
  static std::unique_ptr<WalCheckpointer> Start(const std::string& path, sqlite3* writer,
                                                int pages = 1000);
  // Stops the thread (after a checkpoint in progress) and closes its connection.
  ~WalCheckpointer();
  WalCheckpointer(const WalCheckpointer&) = delete;
  WalCheckpointer& operator=(const WalCheckpointer&) = delete;

 private:
  WalCheckpointer(sqlite3* own, sqlite3* writer, int pages);
  static int OnCommit(void* self, sqlite3* db, const char* name, int pages);
  void Loop();

  sqlite3* own_;
  sqlite3* writer_;
  const int pages_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool due_ = false, stopping_ = false;
  std::thread thread_;
};

}  // namespace shepherd::service
