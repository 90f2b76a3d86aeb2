// The dashboard's downloads of a job, each read from the master when asked (one Client per
// request, so HTTP threads share nothing): its best design as text, as a state-machine
// drawing (SVG, Graphviz in-process) and every finished evaluation as the master's CSV.
//
// Thread safety: free functions; any thread. Failure is a Download with an HTTP status and a
// one-line text body (404: no such job or no design yet; 422: the design is a genome, not a
// state machine; 502: the master did not answer).
#pragma once

#include <cstdint>
#include <string>

#include "shepherd/dashboard/feed.h"

namespace shepherd::dashboard {

struct Download {
  int http_status = 200;
  std::string content_type;
  std::string body;
  std::string filename;  // non-empty: sent as an attachment with this name
};

Download DesignText(const MasterConnection& connection, std::uint64_t job_id);
Download DesignSvg(const MasterConnection& connection, std::uint64_t job_id);
Download EvaluationsCsv(const MasterConnection& connection, std::uint64_t job_id);

}  // namespace shepherd::dashboard
