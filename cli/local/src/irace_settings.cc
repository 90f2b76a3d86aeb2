#include "irace_settings.h"

#include <array>

namespace shepherd::local {
namespace {

using U = SettingUse;

// Every setting of irace 3.5's defaultScenario(), with its default.
constexpr std::array kSettings = {
    // Read by shepherd tune.
    IraceSetting{"parameterFile", U::kPath, "\"./parameters.txt\""},
    IraceSetting{"trainInstancesFile", U::kPath, "\"\""},
    IraceSetting{"trainInstancesDir", U::kPath, "\"./Instances\""},
    IraceSetting{"testInstancesFile", U::kPath, "\"\""},
    IraceSetting{"testInstancesDir", U::kPath, "\"\""},
    IraceSetting{"targetRunner", U::kPath, "\"./target-runner\""},
    IraceSetting{"execDir", U::kPath, "\"./\""},
    IraceSetting{"logFile", U::kPath, "\"./irace.Rdata\""},
    IraceSetting{"configurationsFile", U::kPath, "\"\""},
    IraceSetting{"forbiddenFile", U::kPath, "\"\""},
    IraceSetting{"maxExperiments", U::kInteger, "0", 1},
    IraceSetting{"seed", U::kInteger, "NA", 0},
    IraceSetting{"parallel", U::kInteger, "0", 0},
    IraceSetting{"digits", U::kInteger, "4", 1},
    IraceSetting{"firstTest", U::kInteger, "5", 1},
    IraceSetting{"eachTest", U::kInteger, "1", 1},
    IraceSetting{"testNbElites", U::kInteger, "1", 1},
    IraceSetting{"mu", U::kInteger, "5", 1},
    IraceSetting{"minNbSurvival", U::kInteger, "0", 0},
    IraceSetting{"nbIterations", U::kInteger, "0", 0},
    IraceSetting{"elitistNewInstances", U::kInteger, "1", 1},
    IraceSetting{"confidence", U::kReal, "0.95"},
    // How irace talks to the user or spreads the runs: any value.
    IraceSetting{"scenarioFile", U::kAny, "\"./scenario.txt\""},
    IraceSetting{"debugLevel", U::kAny, "0"},
    IraceSetting{"quiet", U::kAny, "0"},
    IraceSetting{"loadBalancing", U::kAny, "1"},
    IraceSetting{"mpi", U::kAny, "0"},
    IraceSetting{"minMeasurableTime", U::kAny, "0.01"},  // only with maxTime
    IraceSetting{"budgetEstimation", U::kAny, "0.02"},   // only with maxTime
    // Would change the algorithm, or what is run, away from irace 3.5's defaults.
    IraceSetting{"forbiddenExps", U::kDefault, "\"\""},
    IraceSetting{"initConfigurations", U::kDefault, "\"\""},
    IraceSetting{"recoveryFile", U::kDefault, "\"\""},
    IraceSetting{"instances", U::kDefault, "\"\""},
    IraceSetting{"sampleInstances", U::kDefault, "1"},
    IraceSetting{"testInstances", U::kDefault, "\"\""},
    IraceSetting{"testIterationElites", U::kDefault, "0"},
    IraceSetting{"testType", U::kDefault, "\"\""},
    IraceSetting{"targetRunnerLauncher", U::kDefault, "\"\""},
    IraceSetting{"targetRunnerLauncherArgs", U::kDefault, "\"{targetRunner} {targetRunnerArgs}\""},
    IraceSetting{"targetRunnerRetries", U::kDefault, "0"},
    IraceSetting{"targetRunnerData", U::kDefault, "\"\""},
    IraceSetting{"targetRunnerParallel", U::kDefault, "\"\""},
    IraceSetting{"targetEvaluator", U::kDefault, "\"\""},
    IraceSetting{"deterministic", U::kDefault, "0"},
    IraceSetting{"maxTime", U::kDefault, "0"},
    IraceSetting{"batchmode", U::kDefault, "0"},
    IraceSetting{"softRestart", U::kDefault, "1"},
    IraceSetting{"softRestartThreshold", U::kDefault, "\"\""},
    IraceSetting{"elitist", U::kDefault, "1"},
    IraceSetting{"elitistLimit", U::kDefault, "2"},
    IraceSetting{"repairConfiguration", U::kDefault, "\"\""},
    IraceSetting{"capping", U::kDefault, "0"},
    IraceSetting{"cappingType", U::kDefault, "\"median\""},
    IraceSetting{"boundType", U::kDefault, "\"candidate\""},
    IraceSetting{"boundMax", U::kDefault, "0"},
    IraceSetting{"boundDigits", U::kDefault, "0"},
    IraceSetting{"boundPar", U::kDefault, "1"},
    IraceSetting{"boundAsTimeout", U::kDefault, "1"},
    IraceSetting{"postselection", U::kDefault, "0"},
    IraceSetting{"aclib", U::kDefault, "0"},
    IraceSetting{"nbExperimentsPerIteration", U::kDefault, "0"},
    IraceSetting{"nbConfigurations", U::kDefault, "0"},
};

}  // namespace

const IraceSetting* FindIraceSetting(std::string_view name) {
  for (const IraceSetting& s : kSettings) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace shepherd::local
