// `shepherd tune`, building: the scenario's settings -> the engine's job, the parsed space, the
// instances, the target runner, the log and the recovery file.
#include <filesystem>
#include <random>

#include "absl/strings/str_cat.h"
#include "shepherd/common/bounded_file.h"
#include "shepherd/local/irace_configurations.h"
#include "shepherd/local/irace_forbidden.h"
#include "shepherd/local/tune.h"

namespace shepherd::local {
namespace {

namespace fs = std::filesystem;

// Target runners at a time: one thread each.
constexpr int kMaxParallel = 1024;

// A path with a folder part made absolute (the target runner may run in another folder); a bare
// command name is left for PATH.
std::string Absolute(const std::string& path) {
  if (path.find('/') == std::string::npos) return path;
  return fs::absolute(path).lexically_normal().string();
}

absl::Status Invalid(const std::string& setting, absl::string_view why) {
  return absl::InvalidArgumentError(absl::StrCat(setting, ": ", why));
}

// The engine's Iterated F-race options: the scenario's, irace's defaults where unset.
void SetRaceOptions(const IraceScenario& s, proto::IteratedFRaceOptions& f) {
  if (s.digits) f.set_digits(*s.digits);
  if (s.first_test) f.set_first_test(*s.first_test);
  if (s.each_test) f.set_each_test(*s.each_test);
  if (s.mu) f.set_mu(*s.mu);
  if (s.min_survivors) f.set_min_survivors(*s.min_survivors);
  if (s.nb_iterations) f.set_iterations(*s.nb_iterations);
  if (s.elitist_new_instances) f.set_elitist_new_instances(*s.elitist_new_instances);
  if (s.confidence) f.set_confidence(*s.confidence);
  if (s.elitist_limit) f.set_elitist_limit(*s.elitist_limit);
  if (s.nb_configurations) f.set_nb_configurations(*s.nb_configurations);
  if (s.soft_restart_threshold) f.set_soft_restart_threshold(*s.soft_restart_threshold);
  // Set only away from irace's defaults, so that a default run is the job it always was.
  if (!s.soft_restart) f.set_soft_restart(false);
  if (!s.sample_instances) f.set_sample_instances(false);
  if (s.deterministic) f.set_deterministic(true);
}

}  // namespace

absl::StatusOr<TuneSetup> BuildTune(IraceScenario s) {
  TuneSetup t;
  proto::EngineConfig& config = *t.job.mutable_engine();
  t.job.set_method(proto::METHOD_IRACE);
  if (s.max_experiments.value_or(0) <= 0) {
    return Invalid("maxExperiments (--max-experiments)",
                   "the tuning budget was not given: a positive number of target-runner calls");
  }
  if (!s.exec_dir.empty() && !fs::is_directory(s.exec_dir)) {
    return Invalid("execDir (--exec-dir)", absl::StrCat("'", s.exec_dir, "' is not a folder"));
  }
  t.parallel = std::max(1, s.parallel.value_or(1));
  if (t.parallel > kMaxParallel) {
    return Invalid("parallel (--parallel)", absl::StrCat("at most ", kMaxParallel, " target runners at a time"));
  }
  if (s.digits && (*s.digits < 1 || *s.digits > 15)) {
    return Invalid("digits (--digits)", "must be within [1, 15], as in irace");
  }
  t.test_elites = s.test_nb_elites.value_or(1);
  t.log_path = IraceLogPath(s);
  if (!s.recovery_file.empty()) {
    if (fs::absolute(s.recovery_file).lexically_normal() == fs::path(t.log_path).lexically_normal()) {
      return Invalid("recoveryFile (--recovery-file)",
                     absl::StrCat("log file and recovery file should be different '", t.log_path, "'"));
    }
    auto recovery = ReadRecoveryFile(s.recovery_file);
    if (!recovery.ok()) return recovery.status();
    t.recovery = *std::move(recovery);
    // irace takes the seed of the run it resumes.
    s.seed = t.recovery->seed;
  }
  if (s.seed) {
    t.seed = *s.seed;
  } else {
    t.seed = std::random_device{}() & 0x7fffffffu;
    t.seed_drawn = true;
  }
  // The space, parsed once for the engine's text and every reader.
  auto text = ReadBoundedFile(s.parameter_file, "parameterFile");
  if (!text.ok()) return text.status();
  const int digits = s.digits.value_or(4);
  auto space = ParameterSpace::ParseIrace(*text, digits);
  if (!space.ok()) return Invalid(s.parameter_file, space.status().message());
  t.space = *std::move(space);
  config.set_parameter_space(*text);
  SetRaceOptions(s, *config.mutable_frace());
  if (!s.forbidden_file.empty()) {
    auto forbidden = ReadIraceForbidden(s.forbidden_file, t.space);
    if (!forbidden.ok()) return forbidden.status();
    for (std::string& e : *forbidden) config.add_forbidden(std::move(e));
  }
  if (!s.configurations_file.empty()) {
    auto initial = ReadIraceConfigurations(s.configurations_file, t.space);
    if (!initial.ok()) return initial.status();
    const std::size_t given = initial->size();
    const std::vector<std::string> forbidden(config.forbidden().begin(), config.forbidden().end());
    auto dropped = DropForbiddenConfigurations(*initial, forbidden, t.space);
    if (!dropped.ok()) return dropped.status();
    if (*dropped > 0) {
      // irace 3.5 discards them with this warning, and so does tune.
      std::fprintf(stderr, "tune: warning: %d of the %zu initial configurations were forbidden and, "
                   "thus, discarded\n", *dropped, given);
    }
    for (std::string& c : *initial) config.add_initial_configurations(std::move(c));
  }
  auto instances = ReadIraceInstances(s);
  if (!instances.ok()) return instances.status();
  for (const std::string& instance : *instances) config.add_instances(instance);
  auto tests = ReadIraceTestInstances(s);
  if (!tests.ok()) return tests.status();
  t.test_instances = *std::move(tests);
  const std::string runner = s.exec_dir.empty() ? s.target_runner : Absolute(s.target_runner);
  t.runner = TargetRunner{runner, s.exec_dir, s.target_runner_retries, "", s.target_runner_launcher_args};
  if (!s.target_runner_launcher.empty()) {
    // irace's check_launcher_args.
    for (const char* field : {"{targetRunner}", "{targetRunnerArgs}"}) {
      if (s.target_runner_launcher_args.find(field) == std::string::npos) {
        return Invalid("targetRunnerLauncherArgs (--target-runner-args)",
                       absl::StrCat("'", s.target_runner_launcher_args, "' must contain '", field, "'"));
      }
    }
    t.runner.launcher = Absolute(s.target_runner_launcher);
  }
  t.job.set_budget(*s.max_experiments);
  t.job.set_seed(t.seed);
  t.scenario = std::move(s);
  return t;
}

}  // namespace shepherd::local
