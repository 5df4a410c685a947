battswarm_test_dir(analysis_tests battswarm_analysis)
# the plot and report verbs depend only on analysis/, so their exit codes are tested here too
target_sources(analysis_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/cmd_plot.cpp ${PROJECT_SOURCE_DIR}/app/cmd_report.cpp
                                      ${PROJECT_SOURCE_DIR}/app/progress.cpp ${PROJECT_SOURCE_DIR}/app/folder_lock.cpp
                                      ${PROJECT_SOURCE_DIR}/app/option_hint.cpp)
