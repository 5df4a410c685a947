# The live Slurm test: a real single-node cluster on loopback (docs/cluster.md). Label `slurm`, so
# scripts/test.sh leaves it out and scripts/test-slurm.sh runs it as its own CI step; it skips
# (exit 77) where Slurm is not installed.
add_test(NAME slurm_live COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_test.sh $<TARGET_FILE:battswarm>)
set_tests_properties(slurm_live PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 600)
