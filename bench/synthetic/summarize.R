# Summarizes compare.sh outputs, per problem: median [first quartile, third quartile] of the
# final quality (R's default quantiles), number of seeds, the two-sided rank-sum test, the
# Hodges-Lehmann shift (shepherd - irace; negative: shepherd better) with its 95% confidence
# interval, and in how many disjoint blocks of 10 consecutive common seeds (1-10, 11-20, ...)
# shepherd's median is at least as good as irace's (the 10-seed comparison, repeated).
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
blocks <- function(sa, qa, sb, qb) {
  seeds <- sort(intersect(sa, sb))
  won <- 0
  n <- 0
  for (block in split(seeds, (seq_along(seeds) - 1) %/% 10)) {
    if (length(block) < 10) next
    n <- n + 1
    if (median(qa[match(block, sa)]) <= median(qb[match(block, sb)])) won <- won + 1
  }
  sprintf("%d of %d", won, n)
}
cat("problem\tbudget\tseeds\tshepherd\tirace\trank-sum p\tshift [95% CI]\t10-seed blocks\n")
for (p in unique(a[, 2])) {
  x <- as.numeric(a[a[, 2] == p, 5])
  y <- as.numeric(b[b[, 2] == p, 5])
  if (length(y) == 0) next
  w <- wilcox.test(x, y, conf.int = TRUE)
  cat(sprintf("%s\t%s\t%d/%d\t%s\t%s\t%.2f\t%+.3f [%+.3f, %+.3f]\t%s\n", p, a[a[, 2] == p, 3][1],
              length(x), length(y), cell(x), cell(y), w$p.value, w$estimate, w$conf.int[1],
              w$conf.int[2], blocks(as.integer(a[a[, 2] == p, 4]), x, as.integer(b[b[, 2] == p, 4]), y)))
}
