#include "src/wal_checkpointer.h"

#include "spdlog/spdlog.h"

namespace shepherd::service {

std::unique_ptr<WalCheckpointer> WalCheckpointer::Start(const std::string& path,
                                                        sqlite3* writer, int pages) {
  sqlite3* own = nullptr;
  if (sqlite3_open_v2(path.c_str(), &own, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX,
                      nullptr) != SQLITE_OK) {
    spdlog::warn("job store: no checkpoint thread ({}); the committing thread checkpoints",
                 own ? sqlite3_errmsg(own) : "out of memory");
    sqlite3_close(own);
    return nullptr;
  }
  sqlite3_busy_timeout(own, 5000);
  return std::unique_ptr<WalCheckpointer>(new WalCheckpointer(own, writer, pages));
}

WalCheckpointer::WalCheckpointer(sqlite3* own, sqlite3* writer, int pages)
    : own_(own), writer_(writer), pages_(pages) {
  thread_ = std::thread([this] { Loop(); });
  // Replaces SQLite's automatic checkpoint (itself a WAL hook) on the committing connection.
  sqlite3_wal_hook(writer_, &WalCheckpointer::OnCommit, this);
}

WalCheckpointer::~WalCheckpointer() {
  sqlite3_wal_hook(writer_, nullptr, nullptr);
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  cv_.notify_one();
  thread_.join();
  sqlite3_close(own_);
}

int WalCheckpointer::OnCommit(void* self, sqlite3*, const char*, int pages) {
  auto* c = static_cast<WalCheckpointer*>(self);
  if (pages < c->pages_) return SQLITE_OK;
  {
    std::lock_guard<std::mutex> lock(c->mu_);
    if (c->due_) return SQLITE_OK;
    c->due_ = true;
  }
  c->cv_.notify_one();
  return SQLITE_OK;
}

void WalCheckpointer::Loop() {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    cv_.wait(lock, [this] { return due_ || stopping_; });
    if (stopping_) return;
    due_ = false;
    lock.unlock();
    int log = 0, copied = 0;
    const int rc = sqlite3_wal_checkpoint_v2(own_, nullptr, SQLITE_CHECKPOINT_PASSIVE, &log,
                                             &copied);
    if (rc != SQLITE_OK && rc != SQLITE_BUSY) {
      spdlog::warn("job store: checkpoint of the write-ahead log failed: {}",
                   sqlite3_errmsg(own_));
    }
    lock.lock();
  }
}

}  // namespace shepherd::service
