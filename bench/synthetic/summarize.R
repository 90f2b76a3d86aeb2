# Summarizes compare.sh outputs: per problem, median [first quartile, third quartile] of the
# final quality (R's default quantiles), number of seeds, and the two-sided rank-sum test.
# Usage: Rscript bench/synthetic/summarize.R SHEPHERD.tsv[,MORE.tsv...] IRACE.tsv[,MORE.tsv...]
args <- commandArgs(TRUE)
if (length(args) != 2) stop("usage: summarize.R SHEPHERD.tsv[,...] IRACE.tsv[,...]")
read_runs <- function(files) {
  do.call(rbind, lapply(strsplit(files, ",")[[1]], function(f)
    read.table(f, sep = "\t", quote = "", comment.char = "", colClasses = "character")[, 1:5]))
}
a <- read_runs(args[1])
b <- read_runs(args[2])
cell <- function(x) sprintf("%.3f [%.3f, %.3f]", median(x), quantile(x, 0.25), quantile(x, 0.75))
cat("problem\tbudget\tseeds\tshepherd\tirace\trank-sum p\n")
for (p in unique(a[, 2])) {
  x <- as.numeric(a[a[, 2] == p, 5])
  y <- as.numeric(b[b[, 2] == p, 5])
  if (length(y) == 0) next
  cat(sprintf("%s\t%s\t%d/%d\t%s\t%s\t%.2f\n", p, a[a[, 2] == p, 3][1], length(x), length(y),
              cell(x), cell(y), wilcox.test(x, y)$p.value))
}
