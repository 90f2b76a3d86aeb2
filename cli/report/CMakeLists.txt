# shepherd_report: the results folder of an experiment (its CSV tables), the methods compared,
# and the report (box-plots, Friedman ranks, convergence) drawn once and written as SVG (its own
# writer) and as PDF and PNG (cairo). Links common only: it reads files and draws, it never
# simulates or designs.
shepherd_library(shepherd_report
  SOURCES src/method.cc src/results.cc src/svg.cc src/layout.cc src/analysis.cc src/plots.cc
          src/report.cc src/sweep.cc src/sweep_plot.cc src/sweep_report.cc src/figure.cc
  PUBLIC_LIBS shepherd_common absl::status absl::statusor
  PRIVATE_LIBS absl::strings absl::str_format PkgConfig::CAIRO)
