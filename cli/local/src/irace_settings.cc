#include "shepherd/local/irace_settings.h"

#include <array>

namespace shepherd::local {
namespace {

using U = SettingUse;

// Every setting of irace 3.5's defaultScenario(), with its default and its flags.
constexpr std::array kSettings = {
    // Read by shepherd tune.
    IraceSetting{"parameterFile", U::kPath, "\"./parameters.txt\"", 0, "--parameter-file", "-p"},
    IraceSetting{"trainInstancesFile", U::kPath, "\"\"", 0, "--train-instances-file", ""},
    IraceSetting{"trainInstancesDir", U::kPath, "\"./Instances\"", 0, "--train-instances-dir", ""},
    IraceSetting{"testInstancesFile", U::kPath, "\"\"", 0, "--test-instances-file", ""},
    IraceSetting{"testInstancesDir", U::kPath, "\"\"", 0, "--test-instances-dir", ""},
    IraceSetting{"targetRunner", U::kPath, "\"./target-runner\"", 0, "--target-runner", ""},
    IraceSetting{"execDir", U::kPath, "\"./\"", 0, "--exec-dir", ""},
    IraceSetting{"logFile", U::kExecPath, "\"./irace.Rdata\"", 0, "--log-file", "-l"},
    IraceSetting{"configurationsFile", U::kPath, "\"\"", 0, "--configurations-file", ""},
    IraceSetting{"forbiddenFile", U::kPath, "\"\"", 0, "--forbidden-file", ""},
    IraceSetting{"maxExperiments", U::kInteger, "0", 1, "--max-experiments", ""},
    IraceSetting{"seed", U::kInteger, "NA", 0, "--seed", ""},
    IraceSetting{"parallel", U::kInteger, "0", 0, "--parallel", ""},
    IraceSetting{"digits", U::kInteger, "4", 1, "--digits", ""},
    IraceSetting{"firstTest", U::kInteger, "5", 1, "--first-test", ""},
    IraceSetting{"eachTest", U::kInteger, "1", 1, "--each-test", ""},
    IraceSetting{"testNbElites", U::kInteger, "1", 1, "--test-num-elites", ""},
    IraceSetting{"mu", U::kInteger, "5", 1, "--mu", ""},
    IraceSetting{"minNbSurvival", U::kInteger, "0", 0, "--min-survival", ""},
    IraceSetting{"nbIterations", U::kInteger, "0", 0, "--iterations", ""},
    IraceSetting{"elitistNewInstances", U::kInteger, "1", 1, "--elitist-new-instances", ""},
    IraceSetting{"confidence", U::kReal, "0.95", 0, "--confidence", ""},
    // Read too: the engine's and the target runner's options beyond the defaults.
    IraceSetting{"recoveryFile", U::kPath, "\"\"", 0, "--recovery-file", ""},
    IraceSetting{"sampleInstances", U::kBool, "1", 0, "--sample-instances", ""},
    IraceSetting{"targetRunnerRetries", U::kInteger, "0", 0, "--target-runner-retries", ""},
    IraceSetting{"deterministic", U::kBool, "0", 0, "--deterministic", ""},
    IraceSetting{"softRestart", U::kBool, "1", 0, "--soft-restart", ""},
    IraceSetting{"softRestartThreshold", U::kUnit, "\"\"", 0, "--soft-restart-threshold", ""},
    IraceSetting{"elitistLimit", U::kInteger, "2", 0, "--elitist-limit", ""},
    IraceSetting{"nbConfigurations", U::kInteger, "0", 0, "--num-configurations", ""},
    IraceSetting{"targetRunnerLauncher", U::kPath, "\"\"", 0, "--target-runner-launcher", ""},
    IraceSetting{"targetRunnerLauncherArgs", U::kText, "\"{targetRunner} {targetRunnerArgs}\"", 0,
                 "--target-runner-args", ""},
    // How irace talks to the user or spreads the runs: any value.
    IraceSetting{"scenarioFile", U::kAny, "\"./scenario.txt\"", 0, "--scenario", "-s"},
    IraceSetting{"debugLevel", U::kAny, "0", 0, "--debug-level", ""},
    IraceSetting{"quiet", U::kAny, "0", 0, "--quiet", "-q"},
    IraceSetting{"loadBalancing", U::kAny, "1", 0, "--load-balancing", ""},
    IraceSetting{"mpi", U::kAny, "0", 0, "--mpi", ""},
    IraceSetting{"minMeasurableTime", U::kAny, "0.01", 0, "--min-measurable-time", ""},  // only with maxTime
    IraceSetting{"budgetEstimation", U::kAny, "0.02", 0, "--budget-estimation", ""},   // only with maxTime
    // Would change the algorithm, or what is run, away from irace 3.5's defaults.
    IraceSetting{"forbiddenExps", U::kDefault, "\"\"", 0, "", ""},
    IraceSetting{"initConfigurations", U::kDefault, "\"\"", 0, "", ""},
    IraceSetting{"instances", U::kDefault, "\"\"", 0, "", ""},
    IraceSetting{"testInstances", U::kDefault, "\"\"", 0, "", ""},
    IraceSetting{"testIterationElites", U::kDefault, "0", 0, "--test-iteration-elites", ""},
    IraceSetting{"testType", U::kDefault, "\"\"", 0, "--test-type", ""},
    IraceSetting{"targetRunnerData", U::kDefault, "\"\"", 0, "", ""},
    IraceSetting{"targetRunnerParallel", U::kDefault, "\"\"", 0, "", ""},
    IraceSetting{"targetEvaluator", U::kDefault, "\"\"", 0, "--target-evaluator", ""},
    IraceSetting{"maxTime", U::kDefault, "0", 0, "--max-time", ""},
    IraceSetting{"batchmode", U::kDefault, "0", 0, "--batchmode", ""},
    IraceSetting{"elitist", U::kDefault, "1", 0, "--elitist", "-e"},
    IraceSetting{"repairConfiguration", U::kDefault, "\"\"", 0, "", ""},
    IraceSetting{"capping", U::kDefault, "0", 0, "--capping", ""},
    IraceSetting{"cappingType", U::kDefault, "\"median\"", 0, "--capping-type", ""},
    IraceSetting{"boundType", U::kDefault, "\"candidate\"", 0, "--bound-type", ""},
    IraceSetting{"boundMax", U::kDefault, "0", 0, "--bound-max", ""},
    IraceSetting{"boundDigits", U::kDefault, "0", 0, "--bound-digits", ""},
    IraceSetting{"boundPar", U::kDefault, "1", 0, "--bound-par", ""},
    IraceSetting{"boundAsTimeout", U::kDefault, "1", 0, "--bound-as-timeout", ""},
    IraceSetting{"postselection", U::kDefault, "0", 0, "--postselection", ""},
    IraceSetting{"aclib", U::kDefault, "0", 0, "--aclib", ""},
    IraceSetting{"nbExperimentsPerIteration", U::kDefault, "0", 0, "--experiments-per-iteration", ""},
};

}  // namespace

IraceSettingList IraceSettings() { return {kSettings.data(), kSettings.data() + kSettings.size()}; }

const IraceSetting* FindIraceSetting(std::string_view name) {
  for (const IraceSetting& s : kSettings) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace shepherd::local
