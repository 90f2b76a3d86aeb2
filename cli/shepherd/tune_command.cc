// shepherd tune: Iterated F-race (irace 3.5's algorithm) on any irace scenario with an external
// target runner, run locally with K processes at a time. It reads irace's scenario file and
// takes irace's command-line flags with irace's meaning (shepherd's own names are aliases); the
// run itself is shepherd/local/tune.h.
#include <csignal>
#include <filesystem>
#include <cinttypes>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "cli_util.h"
#include "commands.h"
#include "progress_line.h"
#include "absl/strings/str_cat.h"
#include "shepherd/local/tune.h"
#include "shepherd/local/irace_settings.h"

namespace shepherd::cli {
namespace {

struct TuneFlags {
  std::string scenario;
  std::map<std::string, std::string> settings;  // irace setting name -> the flag's text
  std::string instances;                         // --instances: a file of instance lines
  std::string only_test;
  bool check = false, version = false, init = false, json = false;
};

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void OnInterrupt(int) { g_interrupted = 1; }

// The scenario: irace's scenario file (./scenario.txt when none is named and it exists, as
// irace), then each flag over it.
local::IraceScenario ScenarioOf(const TuneFlags& f) {
  local::IraceScenario s;
  std::string file = f.scenario;
  if (file.empty() && std::filesystem::exists("scenario.txt")) {
    std::fprintf(stderr, "tune: warning: a default scenario file './scenario.txt' has been found "
                 "and will be read\n");
    file = "scenario.txt";
  }
  if (!file.empty()) {
    if (absl::Status read = local::ReadIraceScenarioFile(file, &s); !read.ok()) ExitWithError(read);
  }
  if (!f.instances.empty()) {
    // shepherd's --instances: the lines are the instances, no folder in front of them.
    if (!f.settings.count("trainInstancesDir")) s.train_instances_dir.clear();
    if (absl::Status set = local::SetIraceSetting("trainInstancesFile", f.instances, &s); !set.ok()) {
      ExitWithError(set);
    }
  }
  for (const auto& [name, value] : f.settings) {
    if (absl::Status set = local::SetIraceSetting(name, value, &s); !set.ok()) ExitWithError(set);
  }
  return s;
}

void RunTuneCommand(const TuneFlags& f) {
  if (f.version) {
    std::printf("shepherd tune 0.1.0: Iterated F-race as irace 3.5 (irace: An implementation in R "
                "of (Elitist) Iterated Racing, Lopez-Ibanez et al., Operations Research "
                "Perspectives 3:43-58, 2016)\n");
    return;
  }
  if (f.init) ExitWithError("--init: not supported (irace --init copies irace's templates; use it)");
  local::TuneSetup setup = ValueOrExit(local::BuildTune(ScenarioOf(f)));
  if (setup.seed_drawn) {
    std::fprintf(stderr, "tune: no seed given: drawn at random, --seed %" PRIu64 " repeats this run\n",
                 setup.seed);
  }
  if (f.check) {
    if (absl::Status checked = local::CheckTune(setup, stdout); !checked.ok()) {
      std::printf("Check unsuccessful.\n");
      ExitWithError(checked);
    }
    std::printf("Check successful.\n");
    return;
  }
  if (!f.only_test.empty()) {
    local::PrintTestResults(setup, ValueOrExit(local::OnlyTest(setup, f.only_test)), stdout);
    return;
  }
  if (setup.recovery) {
    std::fprintf(stderr, "tune: resuming from '%s': %zu experiments recorded\n",
                 setup.recovery->path.c_str(), setup.recovery->race.size());
  }
  ProgressLine line;
  auto progress = [&](const engine::Progress& p) {
    if (!line.Due(p)) return;
    std::fprintf(stderr, "tune: iteration %d, %" PRId64 "/%" PRId64 " runs", p.iteration, p.results, p.budget);
    if (p.best) std::fprintf(stderr, ", best %" PRIu64 " (mean cost %.6g)", p.best->candidate, p.best->estimated_cost);
    std::fprintf(stderr, "\n");
  };
  // Ctrl-C (or SIGTERM): the run stops at the next result, prints the elites so far and exits 130.
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  auto outcome = local::RunTune(setup, [] { return g_interrupted != 0; }, progress);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!outcome.ok()) ExitWithError(outcome.status());
  local::PrintTune(setup, *outcome, f.json, stdout);
  std::fflush(stdout);
  if (outcome->interrupted) {
    ExitWithError(setup.log_path.empty()
                      ? std::string("tune: interrupted; the elites so far are above")
                      : absl::StrCat("tune: interrupted; the elites so far are above; --recovery-file ",
                                     setup.log_path, " (renamed) resumes the run"),
                  130);
  }
}

// Shepherd's own names of irace's flags, kept as aliases.
const std::map<std::string, std::string>& Aliases() {
  static const auto* aliases = new std::map<std::string, std::string>{
      {"parameterFile", "--parameters"},   {"maxExperiments", "--budget"},
      {"testInstancesFile", "--test-instances"}, {"testNbElites", "--test-elites"},
      {"configurationsFile", "--configurations"}, {"forbiddenFile", "--forbidden"},
      {"logFile", "--log"}};
  return *aliases;
}

}  // namespace

void AddTuneCommand(CLI::App& app) {
  auto f = std::make_shared<TuneFlags>();
  CLI::App* cmd = app.add_subcommand(
      "tune", "Iterated F-race (irace 3.5) on an irace scenario: irace's scenario file and flags");
  cmd->add_option("-s,--scenario", f->scenario,
                  "irace's scenario file (default ./scenario.txt when it exists); every irace 3.5 "
                  "setting is known, the flags below override it (docs/engines.md lists each)");
  cmd->add_flag("-c,--check", f->check,
                "irace's --check: two sampled configurations (testConfig1, testConfig2) and the "
                "initial ones, each run once; exits 0 when every run gives a cost");
  cmd->add_flag("-v,--version", f->version, "print the version and what it implements");
  cmd->add_flag("-i,--init", f->init, "irace's --init (not supported: use irace's)");
  cmd->add_option("--only-test", f->only_test,
                  "irace's --only-test FILE: run the configurations of FILE (a configurationsFile) "
                  "on the test instances, no race");
  cmd->add_option("--instances", f->instances,
                  "instances file, one instance a line, no folder in front (trainInstancesFile "
                  "with trainInstancesDir = \"\")");
  cmd->add_flag("--json", f->json, "print the elites, budget use and test results as one JSON object");
  for (const local::IraceSetting* s = local::IraceSettings().begin; s != local::IraceSettings().end; ++s) {
    if (s->flag.empty() || s->name == "scenarioFile") continue;
    const std::string name(s->name), flag(s->flag), short_flag(s->short_flag), dflt(s->irace_default);
    std::string names = short_flag.empty() ? flag : short_flag + "," + flag;
    const auto alias = Aliases().find(name);
    if (alias != Aliases().end()) names += "," + alias->second;
    std::string help = "irace's " + name;
    if (dflt != "\"\"" && dflt != "NA") help += " (default " + dflt + ")";
    if (s->use == local::SettingUse::kDefault) absl::StrAppend(&help, "; only its default is supported");
    if (s->use == local::SettingUse::kAny) absl::StrAppend(&help, "; accepted, no effect here");
    if (name == "quiet") {
      cmd->add_flag_callback(names, [f] { f->settings["quiet"] = "1"; }, help);
      continue;
    }
    cmd->add_option_function<std::string>(
           names, [f, name](const std::string& v) { f->settings[name] = v; }, help)
        ->group("irace's flags (docs/engines.md)");
  }
  cmd->callback([f] { RunTuneCommand(*f); });
  cmd->footer(
      "irace's flags with irace's meaning: `shepherd tune -s scenario.txt --max-experiments 1000` "
      "runs what `irace -s scenario.txt --max-experiments 1000` runs. It writes its log by default "
      "(irace's logFile, ./irace.Rdata, as CSV: ./irace.csv; docs/engines.md, \"The tune log\"); "
      "Ctrl-C prints the elites so far and exits 130, and --recovery-file LOG resumes the run.");
}

}  // namespace shepherd::cli
