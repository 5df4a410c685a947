# app: the battswarm command line (run, check, show, batch, merge, slurm, plot, report, render, view, tune).
# NLopt (Debian libnlopt-dev): the derivative-free search of `battswarm tune`
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
file(GLOB APP_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM APP_LIB_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(battswarm_app STATIC ${APP_LIB_SOURCES})
target_link_libraries(battswarm_app PUBLIC battswarm_sim battswarm_render battswarm_analysis battswarm_viewer PkgConfig::NLOPT)
add_executable(battswarm main.cpp)
target_link_libraries(battswarm PRIVATE battswarm_app)
install(TARGETS battswarm RUNTIME DESTINATION bin)  # with include/battswarm/plugin.h (top level)
# docs/config.md's key table is compiled in: its meaning column is each key's doc line in the
# JSON Schema of `battswarm show --schema`
set(CONFIG_MD ${PROJECT_SOURCE_DIR}/docs/config.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CONFIG_MD})
file(READ ${CONFIG_MD} CONFIG_MD_TEXT)
string(FIND "${CONFIG_MD_TEXT}" "## Every run config key" _at)
string(SUBSTRING "${CONFIG_MD_TEXT}" ${_at} -1 CONFIG_KEY_TABLE)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/config_docs.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/config_docs.h @ONLY)
target_include_directories(battswarm_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# a build tree's binary finds `base:` files in the source's configs/ (an installed one in share/battswarm/configs)
target_compile_definitions(battswarm_app PRIVATE BATTSWARM_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION share/battswarm/configs)
