cmake_minimum_required(VERSION 3.25)
project(battswarm VERSION 0.1.0 LANGUAGES C CXX)

# battswarm: energy-aware swarm foraging workbench (ODE + OSMesa + OpenCV + Cairo).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(BATTSWARM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(BATTSWARM_WERROR "Treat warnings in the project's own code as errors" ON)
option(BATTSWARM_BENCHMARKS "Build the Google Benchmark suites" ON)
option(BATTSWARM_DOCGEN "Build docgen and the doc-number tests (label docs)" ON)
option(BATTSWARM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only, ASan+UBSan)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(GTest REQUIRED)
if(BATTSWARM_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# One interface target carries the warning and sanitizer flags for project code only.
add_library(battswarm_flags INTERFACE)
target_compile_options(battswarm_flags INTERFACE -Wall -Wextra -Wpedantic)
if(BATTSWARM_WERROR)
  target_compile_options(battswarm_flags INTERFACE -Werror)
endif()
if(BATTSWARM_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized misfires inside libstdc++ (std::regex, std::function) under ASan
  # The product code (the libraries and the program) under ASan+UBSan; the test executables' own
  # code (their set-up and checks, target property BATTSWARM_TEST_CODE) under ASan only: UBSan's
  # null and alignment checks at every pointer and reference doubled its compile time, and that
  # compile was half of CI's sanitizer stage (docs/testing.md)
  set(_battswarm_ubsan $<NOT:$<BOOL:$<TARGET_PROPERTY:BATTSWARM_TEST_CODE>>>)
  target_compile_options(battswarm_flags INTERFACE -fsanitize=address $<${_battswarm_ubsan}:-fsanitize=undefined>
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined -Wno-maybe-uninitialized)
  target_link_options(battswarm_flags INTERFACE -fsanitize=address,undefined)
endif()
target_include_directories(battswarm_flags INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include
                           ${PROJECT_BINARY_DIR}/generated)
# the plugin interface, for plugins built out of tree (docs/extending.md)
install(FILES include/battswarm/plugin.h DESTINATION include/battswarm)

# Library versions, read once at configure time: the runtime ones battswarm links (recorded in
# every provenance.json), and the test-only ones (GoogleTest, Google Benchmark) that only
# `--version` names, apart, since no output depends on them.
set(BATTSWARM_LIB_VERSIONS "")
foreach(_m ode osmesa opencv4 eigen3 yaml-cpp cairo)
  execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --modversion ${_m} OUTPUT_VARIABLE _v
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  string(APPEND BATTSWARM_LIB_VERSIONS "{\"${_m}\", \"${_v}\"}, ")
endforeach()
execute_process(COMMAND dpkg-query -W -f=\${Version} libosmesa6
                OUTPUT_VARIABLE MESA_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND dpkg-query -W -f=\${Version} libgtest-dev
                OUTPUT_VARIABLE GTEST_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND ${PKG_CONFIG_EXECUTABLE} --modversion benchmark OUTPUT_VARIABLE BENCHMARK_VERSION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
string(APPEND BATTSWARM_LIB_VERSIONS "{\"mesa\", \"${MESA_VERSION}\"}")
set(BATTSWARM_TEST_LIB_VERSIONS "{\"gtest\", \"${GTEST_VERSION}\"}, {\"benchmark\", \"${BENCHMARK_VERSION}\"}")
file(WRITE ${PROJECT_BINARY_DIR}/generated/battswarm_libs.h.in
     "#pragma once\n#define BATTSWARM_LIB_VERSIONS ${BATTSWARM_LIB_VERSIONS}\n#define BATTSWARM_TEST_LIB_VERSIONS ${BATTSWARM_TEST_LIB_VERSIONS}\n#define BATTSWARM_COMPILER \"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"\n")
configure_file(${PROJECT_BINARY_DIR}/generated/battswarm_libs.h.in ${PROJECT_BINARY_DIR}/generated/battswarm_libs.h COPYONLY)

# Version and git commit baked in for provenance (re-read at every build).
add_custom_target(battswarm_version ALL
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${PROJECT_BINARY_DIR}/generated/battswarm_version.h
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/scripts/version.cmake
  BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/battswarm_version.h)

add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(analysis)
add_subdirectory(viewer)
add_subdirectory(app)
if(BATTSWARM_DOCGEN)
  add_subdirectory(tools)
endif()

enable_testing()
add_subdirectory(tests)
