# The bad-input corpus (*.yaml here, format in README.md): one test per case, each running the
# real binary. The runner links no battswarm library, so a case costs one small process.
battswarm_test_dir(bad_input_tests "battswarm_flags;yaml-cpp" NEEDS_BINARY)
