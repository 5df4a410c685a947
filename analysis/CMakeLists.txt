# analysis: recorded CSVs -> statistics -> Cairo figures and a Markdown report.
file(GLOB ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(battswarm_analysis STATIC ${ANALYSIS_SOURCES})
# the shipped analyses (configs/analyses/*.yaml) are compiled in, so a report needs no configs/ folder
set(PAPER_CLAIMS_FILE ${PROJECT_SOURCE_DIR}/configs/analyses/paper_claims.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PAPER_CLAIMS_FILE})
file(READ ${PAPER_CLAIMS_FILE} PAPER_CLAIMS_YAML)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/shipped_analyses.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/analysis/shipped_analyses.h @ONLY)
target_include_directories(battswarm_analysis PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(battswarm_analysis PUBLIC battswarm_flags PkgConfig::CAIRO yaml-cpp)
