// shepherd experiment: the paper's protocol (SPEC 8) as one command, into a results folder.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "cli_util.h"
#include "commands.h"
#include "shepherd/json/json.h"
#include "service_cli.h"
#include "shepherd/command_line/command_line.h"
#include "shepherd/experiment/runner.h"
#include "shepherd/experiment/spec.h"

namespace shepherd::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void RequestStop(int) { g_stop.store(true); }

struct ExperimentOptions {
  std::string file;
  std::string out;
  std::string master;
  std::string curve_master_key;
  std::string curve_key;
  bool local = false;
  int threads = 2;
  bool json = false;
  int jobs_at_once = 8;
  bool keep_jobs = false;
};

void RunExperimentCommand(const ExperimentOptions& opt) {
  if (!opt.master.empty() && opt.local) ExitWithError("give one of --master ADDR or --local");
  if (opt.keep_jobs && opt.master.empty()) ExitWithError("--keep-jobs needs --master");
  if (opt.threads < 1) ExitWithError("--threads must be at least 1");
  (void)CurveKeysOrExit(opt.curve_master_key, opt.curve_key);  // bad key files: fail now
  auto experiment = experiment::LoadExperimentFile(opt.file);
  if (!experiment.ok()) ExitWithError(experiment.status());
  std::string out = opt.out;
  if (out.empty()) {
    out = "results/" + (experiment->spec.name().empty() ? std::string("experiment")
                                                        : experiment->spec.name());
  }
  experiment::RunOptions options;
  options.threads = opt.threads;
  options.master = opt.master;
  options.jobs_at_once = opt.jobs_at_once;
  options.keep_jobs = opt.keep_jobs;
  options.master_curve_key = opt.curve_master_key;
  options.curve_key = opt.curve_key;
  options.progress = opt.json ? &std::cerr : &std::cout;  // --json: stdout holds the object alone
  options.stop = &g_stop;
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  auto summary = experiment::RunExperiment(*experiment, out, options);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!summary.ok()) ExitWithError(summary.status());
  if (opt.json) {
    std::printf("{\"planned\":%d,\"done\":%d,\"done_now\":%d,\"already_done\":%d,"
                "\"simulations\":%s,\"results\":%s,\"stopped\":%s}\n",
                summary->planned, summary->already_done + summary->done_now, summary->done_now,
                summary->already_done, json::Number(static_cast<std::int64_t>(summary->simulations)).c_str(),
                json::String(out).c_str(), summary->stopped ? "true" : "false");
    if (summary->stopped) ExitWithError("experiment stopped before the end", 3);
    return;
  }
  std::printf("%d of %d runs done (%d now, %d before), %lld simulations; results in %s\n",
              summary->already_done + summary->done_now, summary->planned, summary->done_now,
              summary->already_done, static_cast<long long>(summary->simulations), out.c_str());
  if (summary->stopped) {
    std::printf("stopped: run the same command again to resume\n");
    ExitWithError("experiment stopped before the end", 3);
  }
}

}  // namespace

void AddExperimentCommand(CLI::App& app) {
  auto opt = std::make_shared<ExperimentOptions>();
  CLI::App* cmd = app.add_subcommand(
      "experiment",
      "Run an experiment (scenarios x methods x design runs, then assessment) into a results "
      "folder; stop with Ctrl-C and run again to resume");
  cmd->add_option("EXPFILE", opt->file, "experiment spec, e.g. configs/experiments/quick.txtpb")
      ->required();
  cmd->add_option("--out", opt->out, "results folder (default results/<experiment name>)");
  cmd->add_option("--master", opt->master, "run the design runs as jobs on this master (tcp://HOST:PORT)");
  AddCurveOptions(cmd, &opt->curve_master_key, &opt->curve_key);
  cmd->add_flag("--local", opt->local, "run everything in this process (the default)");
  cmd->add_option("--jobs-at-once", opt->jobs_at_once,
                  "with --master: design runs submitted at once (results written in plan order)")
      ->capture_default_str()
      ->check(command_line::IntegerRange(1, 256));
  cmd->add_flag("--keep-jobs", opt->keep_jobs,
                "with --master: when stopped or failing, leave the design runs under way on the "
                "master; running the command again follows them (always: it never submits a run "
                "the master already has)");
  cmd->add_option("--threads", opt->threads, "simulations at a time with --local")
      ->capture_default_str();
  cmd->add_flag("--json", opt->json,
                "print the summary as one JSON object (progress goes to stderr)");
  cmd->callback([opt] { RunExperimentCommand(*opt); });
}

}  // namespace shepherd::cli
