# Replays every input the fuzzers ever crashed on (tests/data/fuzz_regressions/<target>/) through
# the same harnesses, in the normal build (no clang or sanitizers needed).
kw_add_test(fuzz_regression_test DEPS kw_fuzz_harness)
