# SPEC 1's measured figures through `shepherd sense`'s code path (cli/sense), and the command.
shepherd_test(sense_test
  SOURCES spec_figures_test.cc scene_test.cc wheels_test.cc
  LIBS shepherd_sense shepherd_sim shepherd_sim_testing)
# Runs the `shepherd` binary once per case (a few ms each): needs the whole build.
shepherd_test(sense_cli_test
  SOURCES sense_cli_test.cc
  LIBS shepherd_common
  LABELS e2e)
