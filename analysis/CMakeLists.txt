# analysis/: what is read from result files: comparisons and checks (compare/), the HTML report
# (report/).
ab_subdirectories(compare report)
