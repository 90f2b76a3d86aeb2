#include "shepherd/dashboard/downloads.h"

#include "absl/strings/str_cat.h"
#include "shepherd/client/client.h"
#include "shepherd/control/fsm_string.h"
#include "shepherd/graphviz/render.h"

namespace shepherd::dashboard {
namespace {

Download Failure(const absl::Status& status) {
  Download d;
  d.http_status = absl::IsNotFound(status) ? 404 : absl::IsInvalidArgument(status) ? 400 : 502;
  d.content_type = "text/plain; charset=utf-8";
  d.body = absl::StrCat(status.message(), "\n");
  return d;
}

// The job's best controller, or a failed Download.
absl::StatusOr<std::string> BestController(const MasterConnection& c, std::uint64_t job_id) {
  client::Client client(c.master, c.timeout_ms, c.curve);
  auto result = client.Result(job_id);
  if (!result.ok()) return result.status();
  if (!result->has_best()) return absl::NotFoundError(absl::StrCat("job ", job_id, " has no design yet"));
  return result->best().controller();
}

}  // namespace

Download DesignText(const MasterConnection& connection, std::uint64_t job_id) {
  auto controller = BestController(connection, job_id);
  if (!controller.ok()) return Failure(controller.status());
  return {200, "text/plain; charset=utf-8", *controller + "\n",
          absl::StrCat("job-", job_id, "-design.txt")};
}

Download DesignSvg(const MasterConnection& connection, std::uint64_t job_id) {
  auto controller = BestController(connection, job_id);
  if (!controller.ok()) return Failure(controller.status());
  auto fsm = control::ParseFsm(*controller);
  if (!fsm.ok()) {
    return {422, "text/plain; charset=utf-8",
            "the design is not a Pistacchio state machine (an EvoCMY genome has no drawing)\n", ""};
  }
  auto svg = graphviz::DotToSvg(control::FsmToDot(*fsm, "design"));
  if (!svg.ok()) return Failure(svg.status());
  return {200, "image/svg+xml", *svg, ""};
}

Download EvaluationsCsv(const MasterConnection& c, std::uint64_t job_id) {
  client::Client client(c.master, c.timeout_ms, c.curve);
  auto rows = client.Evaluations(job_id);
  if (!rows.ok()) return Failure(rows.status());
  return {200, "text/csv; charset=utf-8", client::EvaluationsCsv(job_id, *rows),
          absl::StrCat("job-", job_id, "-evaluations.csv")};
}

}  // namespace shepherd::dashboard
