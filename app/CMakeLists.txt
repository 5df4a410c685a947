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
