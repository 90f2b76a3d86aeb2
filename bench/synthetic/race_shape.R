# Summarizes the call logs written by race_shape.sh: means over seeds, per tool.
# Usage: Rscript bench/synthetic/race_shape.R DIR   (DIR holds best.txt and TOOL-SEED.calls)
dir <- commandArgs(TRUE)[1]
best <- read.table(file.path(dir, "best.txt"), colClasses = "character")
shape <- function(tool, seed, id) {
  calls <- read.table(file.path(dir, sprintf("%s-%s.calls", tool, seed)), colClasses = "character")
  runs <- table(calls[, 1])
  c(calls = nrow(calls), configurations = length(runs),
    rows = nrow(unique(calls[, 2:3])), best_runs = as.numeric(runs[id]),
    raced_10_rows = sum(runs >= 10))
}
cat("tool\tseeds\tcalls\tconfigurations\trows\tbest_runs\traced_10_rows\n")
for (tool in unique(best[, 1])) {
  b <- best[best[, 1] == tool, ]
  m <- colMeans(t(mapply(shape, tool, b[, 2], b[, 3])))
  cat(sprintf("%s\t%d\t%s\n", tool, nrow(b), paste(sprintf("%.1f", m), collapse = "\t")))
}
