// shepherd report: rebuilds every figure and the summary of a results folder from its CSVs.
#include <cstdio>
#include <memory>
#include <string>

#include "cli_util.h"
#include "commands.h"
#include "shepherd/report/report.h"

namespace shepherd::cli {
namespace {

struct ReportOptions {
  std::string results;
  std::string out;
  double confidence = 0.95;
};

void RunReport(const ReportOptions& opt) {
  if (!(opt.confidence > 0 && opt.confidence < 1)) ExitWithError("--confidence must be in (0, 1)");
  const std::string out = opt.out.empty() ? opt.results + "/report" : opt.out;
  auto summary = experiment::WriteReport(opt.results, out, opt.confidence);
  if (!summary.ok()) ExitWithError(summary.status());
  std::fputs(summary->c_str(), stdout);
  const bool sweep = summary->find("\nBudget sweep") != std::string::npos;
  std::printf("\nreport: %s/report.html (figures boxplots, friedman, convergence as .svg, .pdf, .png and their "
              "data as .csv; summary.txt%s)\n",
              out.c_str(), sweep ? "; budget sweep: sweep-SCENARIO.{svg,pdf,png,csv}, sweep.csv" : "");
}

}  // namespace

void AddReportCommand(CLI::App& app) {
  auto opt = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Rebuild an experiment's figures (SVG, PDF and PNG for print: 3.5 or 7.16 in wide, text >= 7 pt; each "
      "with its data as CSV), HTML page and summary table from its CSVs");
  cmd->add_option("RESULTS_DIR", opt->results, "results folder of `shepherd experiment`")->required();
  cmd->add_option("--out", opt->out, "where to write the report (default RESULTS_DIR/report)");
  cmd->add_option("--confidence", opt->confidence, "of the Friedman intervals")->capture_default_str();
  cmd->callback([opt] { RunReport(*opt); });
}

}  // namespace shepherd::cli
