# Method plugins: small real plugins built here (a faulty policy, another ABI version, a whole
# controller), the tests that load them into the real binary, and the examples built out of
# tree as a user builds them (docs/extending.md). Label: plugins.
foreach(p faulty_policy other_abi wander_controller no_entry)
  file(GLOB src ${CMAKE_CURRENT_SOURCE_DIR}/${p}.c*)
  add_library(test_${p} MODULE ${src})
  # no battswarm_flags: a plugin is built apart from the host (no sanitizers, its own flags)
  target_include_directories(test_${p} PRIVATE ${PROJECT_SOURCE_DIR}/include)
endforeach()

add_executable(plugin_tests plugin_test.cpp ${PROJECT_SOURCE_DIR}/tests/lsan_suppressions.cpp)
target_link_libraries(plugin_tests PRIVATE battswarm_app GTest::gtest_main)
set_target_properties(plugin_tests PROPERTIES BATTSWARM_TEST_CODE ON)
target_compile_definitions(plugin_tests PRIVATE BATTSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           BATTSWARM_BINARY="$<TARGET_FILE:battswarm>"
                           TEST_PLUGIN_DIR="$<TARGET_FILE_DIR:test_faulty_policy>")
add_dependencies(plugin_tests battswarm test_faulty_policy test_other_abi test_wander_controller test_no_entry)
gtest_discover_tests(plugin_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS plugins)

# the examples, configured and built from the source tree with cmake as a user would, then run
add_test(NAME plugins_examples
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/examples_work -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/examples_test.cmake)
set_tests_properties(plugins_examples PROPERTIES LABELS plugins TIMEOUT 900)
