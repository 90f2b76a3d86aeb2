// shepherd-master-testing: shepherd-master (same options, same behaviour) whose every job runs
// the synthetic engine (synthetic_engine.h) instead of the design engines. For tests and
// benchmarks of the service only (docs/service.md); never installed.
#include "shepherd/master/master_main.h"
#include "shepherd/service/testing/synthetic_engine.h"

int main(int argc, char** argv) {
  return shepherd::master::MasterMain(argc, argv, "shepherd-master-testing",
                                      shepherd::service::SyntheticEngineFactory());
}
