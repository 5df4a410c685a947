# every number of the results docs comes from docs/results/: the committed docs must be what docgen makes
add_test(NAME DocNumbers.CommittedDocsMatchResults COMMAND docgen ${PROJECT_SOURCE_DIR} --check)
# and the check fails on a changed number or a hand-typed one
add_test(NAME DocNumbers.CheckCatchesHandEdits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_numbers_test.sh $<TARGET_FILE:docgen> ${PROJECT_SOURCE_DIR})
# each reads every committed batch several times: minutes under ASan+UBSan, where the sanitizer
# stage leaves them out (label docs): docgen reads only committed files, and the normal stage runs them
set_tests_properties(DocNumbers.CommittedDocsMatchResults DocNumbers.CheckCatchesHandEdits PROPERTIES TIMEOUT 1800 LABELS docs)
# the sensitivity study's committed reports are what its committed raw runs give (scripts/study-from-results.sh)
add_test(NAME DocNumbers.StudyReportsComeFromTheCommittedRuns
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_from_results_test.sh $<TARGET_FILE:battswarm> ${PROJECT_SOURCE_DIR})
set_tests_properties(DocNumbers.StudyReportsComeFromTheCommittedRuns PROPERTIES TIMEOUT 1800 LABELS docs)
# scripts/compare-argos.sh's bad input (no ARGoS is built: stand-in checkouts)
add_test(NAME CompareArgos.BadInput
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_argos_args_test.sh $<TARGET_FILE:battswarm> ${PROJECT_SOURCE_DIR})
set_tests_properties(CompareArgos.BadInput PROPERTIES TIMEOUT 120 LABELS docs)
# the speed tables are what docs/bench/ gives, and their prose has no hand-typed number
add_test(NAME DocNumbers.SpeedTablesComeFromTheBenchJson
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/speed_table_test.sh $<TARGET_FILE:docgen> ${PROJECT_SOURCE_DIR})
set_tests_properties(DocNumbers.SpeedTablesComeFromTheBenchJson PROPERTIES TIMEOUT 1800 LABELS docs)
# scripts/batch-efficiency.sh: its bad input, and a small batch measured for real
add_test(NAME BatchEfficiency.BadInputAndASmallMeasurement
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_efficiency_test.sh $<TARGET_FILE:battswarm> ${PROJECT_SOURCE_DIR})
set_tests_properties(BatchEfficiency.BadInputAndASmallMeasurement PROPERTIES TIMEOUT 300 LABELS docs)
# scripts/compare-batches.py: Welch and Holm on hand-checked cells, a batch against itself, bad input
add_test(NAME CompareBatches.WelchHolmAndBadInput
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare_batches_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(CompareBatches.WelchHolmAndBadInput PROPERTIES TIMEOUT 120 LABELS docs)
