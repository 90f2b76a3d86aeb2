# The two plots irace users draw most (iraceplot's boxplot_test and parallel_coord), from the
# log `shepherd tune` writes (irace.csv), in base R:
#   Rscript plot-tune-log.R irace.csv plots.pdf
args <- commandArgs(trailingOnly = TRUE)
log <- read.csv(if (length(args) >= 1) args[1] else "irace.csv")
pdf(if (length(args) >= 2) args[2] else "tune-log.pdf")
# 1. The test phase: the cost of each tested elite on each test instance.
test <- subset(log, event == "test")
if (nrow(test) > 0) {
  boxplot(cost ~ configuration, data = test, xlab = "configuration", ylab = "cost on the test instances")
}
# 2. The elites of each iteration, one line each through their numeric parameters (scaled to
# [0, 1] over the elites), coloured by iteration.
elites <- subset(log, event == "elite")
params <- names(log)[(which(names(log) == "instances") + 1):ncol(log)]
numeric <- params[sapply(elites[params], is.numeric)]
if (nrow(elites) > 0 && length(numeric) > 0) {
  scale01 <- function(x) (x - min(x, na.rm = TRUE)) / max(diff(range(x, na.rm = TRUE)), 1e-12)
  scaled <- sapply(elites[numeric], scale01)
  matplot(t(matrix(scaled, nrow = nrow(elites))), type = "l", lty = 1, col = elites$iteration,
          xaxt = "n", xlab = "", ylab = "value (scaled)")
  axis(1, at = seq_along(numeric), labels = numeric)
  legend("topright", legend = paste("iteration", unique(elites$iteration)),
         col = unique(elites$iteration), lty = 1)
}
invisible(dev.off())
