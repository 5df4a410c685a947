# analysis: recorded CSVs -> statistics -> Cairo figures and a Markdown report.
file(GLOB ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(battswarm_analysis STATIC ${ANALYSIS_SOURCES})
target_link_libraries(battswarm_analysis PUBLIC battswarm_flags PkgConfig::CAIRO)
