// shepherd-master: the Shepherd design service's master.
//   shepherd-master --listen tcp://HOST:PORT --status tcp://HOST:PORT --state-dir DIR
//                   [--log-level L] [--heartbeat-ms N] [--liveness N]
//                   [--max-open-jobs N] [--max-open-jobs-per-client N]
//                   [--max-evaluations-per-job N]
//                   [--curve-secret-key MASTER.key --curve-allowed-dir DIR]
// The options and the run itself are shepherd::master::MasterMain (master_main.h).
#include "shepherd/master/master_main.h"

int main(int argc, char** argv) {
  return shepherd::master::MasterMain(argc, argv, "shepherd-master",
                                      shepherd::service::DefaultEngineFactory());
}
