# The reference decisions of irace 3.5 (Debian r-cran-irace) for tests/common/forbidden_test.cc:
# 300 configurations of bench/synthetic/mixed8.txt drawn by irace, each allowed or forbidden by
# irace's checkForbidden. Run from the source folder: Rscript tests/irace/forbidden_irace/decisions.R
suppressMessages(library(irace))
p <- readParameters("bench/synthetic/mixed8.txt")
f <- irace:::readForbiddenFile("tests/irace/forbidden_irace/forbidden.txt")
set.seed(11)
confs <- irace:::sampleUniform(p, 300, 4)
confs$.PARENT. <- NULL
confs$.ID. <- seq_len(nrow(confs))
kept <- irace:::checkForbidden(confs, f)
dec <- ifelse(confs$.ID. %in% kept$.ID., "allowed", "forbidden")
out <- confs[, c("algo","temp","pop","mut","tabu","ls","iters","level")]
write.table(cbind(out, decision = dec), "tests/irace/forbidden_irace/decisions.txt", quote = FALSE, row.names = FALSE)
cat(sum(dec == "forbidden"), "forbidden of", nrow(confs), "\n")
