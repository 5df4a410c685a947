# Two battery-policy plugins for battswarm, built as a user builds their own (docs/extending.md):
#   cmake -S examples/plugins -B build-plugins -DBATTSWARM_INCLUDE_DIR=/path/to/battswarm/include
#   cmake --build build-plugins
# BATTSWARM_INCLUDE_DIR is the folder holding battswarm/plugin.h: the source tree's include/, or
# the include/ of an installed battswarm (cmake --install); it is searched for when not given.
cmake_minimum_required(VERSION 3.16)
project(battswarm_example_plugins C)

find_path(BATTSWARM_INCLUDE_DIR battswarm/plugin.h REQUIRED
          HINTS ${CMAKE_CURRENT_SOURCE_DIR}/../../include)

foreach(plugin fixed_threshold bandit_threshold)
  add_library(${plugin} MODULE ${plugin}.c)
  target_include_directories(${plugin} PRIVATE ${BATTSWARM_INCLUDE_DIR})
  target_compile_options(${plugin} PRIVATE -Wall -Wextra)
  set_target_properties(${plugin} PROPERTIES PREFIX "lib" C_STANDARD 99)
endforeach()
