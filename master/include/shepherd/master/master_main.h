// shepherd-master's command line and lifetime (options, logging, signals, Master::Run) as a
// function, so that one main() is shepherd-master (the design engines) and the test-only
// shepherd-master-testing (master/service/testing) is the same process with the synthetic
// engine: production code never contains test engines.
#pragma once

#include <string_view>

#include "shepherd/service/engine_factory.h"

namespace shepherd::master {

// Parses argv (see master/main.cc for the options), runs a master whose jobs get their engines
// from `engines` until SIGTERM or SIGINT, and returns the process's exit code. `name` is the
// program name in messages and logs. Call once per process (installs signal handlers).
int MasterMain(int argc, char** argv, std::string_view name, service::EngineFactory engines);

}  // namespace shepherd::master
