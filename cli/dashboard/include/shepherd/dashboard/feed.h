// The dashboard's feed: one thread that keeps a Board current from the master, through the
// client API (cli/client): every job once at the start and every few seconds (ListJobs), each
// job status the status socket publishes (StatusWatch) as it comes, and the workers every
// second (ListWorkers). When the master does not answer, the board says so and the feed
// retries every second.
//
// Ownership: the Feed owns its thread and its connections; it borrows the Board, which must
// outlive it. Stop() (or the destructor) joins the thread.
#pragma once

#include <atomic>
#include <string>
#include <thread>

#include "shepherd/curve/curve.h"
#include "shepherd/dashboard/board.h"

namespace shepherd::dashboard {

// How the dashboard reaches the master: its address, the reply timeout and this client's
// CURVE keys (none: plain TCP).
struct MasterConnection {
  std::string master;
  int timeout_ms = 3000;
  shepherd::CurveClientKeys curve;
};

class Feed {
 public:
  Feed(MasterConnection connection, Board* board);
  ~Feed();
  Feed(const Feed&) = delete;
  Feed& operator=(const Feed&) = delete;

  void Stop();

 private:
  void Run();
  // One connection's life: returns when the master stops answering (board error set) or on Stop.
  void Follow();

  MasterConnection connection_;
  Board* board_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace shepherd::dashboard
