# libFuzzer targets for the input readers (configs, overrides, batch files, CSVs, trajectory.bin) (BATTSWARM_FUZZ=ON, clang only; scripts/fuzz.sh builds
# and runs them). Only the readers are compiled with coverage and the sanitizers.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BATTSWARM_FUZZ needs clang, whose runtime has libFuzzer: "
                      "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 (scripts/fuzz.sh does this)")
endif()
# all of sim/: config validation counts start spots and resource room with placement's own code
file(GLOB FUZZ_SIM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/sim/*.cpp ${PROJECT_SOURCE_DIR}/sim/methods/*.cpp)
# a batch file's analysis: section is checked by the analysis engine (analysis/declared*): all of
# analysis/ but the Cairo figures
file(GLOB FUZZ_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/analysis/*.cpp)
list(FILTER FUZZ_ANALYSIS_SOURCES EXCLUDE REGEX "/(plot|figures|plot_any)\\.cpp$")
add_library(battswarm_fuzz_readers STATIC
  ${FUZZ_SIM_SOURCES}
  ${PROJECT_SOURCE_DIR}/app/batch_spec.cpp
  ${PROJECT_SOURCE_DIR}/app/batch_files.cpp
  ${PROJECT_SOURCE_DIR}/app/folder_lock.cpp
  ${PROJECT_SOURCE_DIR}/app/slurm_options.cpp
  ${PROJECT_SOURCE_DIR}/app/slurm_script.cpp
  ${PROJECT_SOURCE_DIR}/app/run_cost.cpp
  ${PROJECT_SOURCE_DIR}/app/stop_signals.cpp
  ${PROJECT_SOURCE_DIR}/render/outputs.cpp
  ${FUZZ_ANALYSIS_SOURCES})
add_dependencies(battswarm_fuzz_readers battswarm_version)
target_link_libraries(battswarm_fuzz_readers PUBLIC battswarm_flags PkgConfig::ODE Eigen3::Eigen yaml-cpp)
# a fuzzed config must never dlopen whatever file it names (sim/plugin.cpp refuses under this)
target_compile_definitions(battswarm_fuzz_readers PUBLIC BATTSWARM_FUZZING=1)
# the shipped analyses compiled in (analysis/CMakeLists.txt writes the header)
target_include_directories(battswarm_fuzz_readers PUBLIC ${PROJECT_BINARY_DIR}/analysis/generated)
# any sanitizer report stops the fuzzer: UBSan does not recover
target_compile_options(battswarm_fuzz_readers PUBLIC -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
target_link_options(battswarm_fuzz_readers PUBLIC -fsanitize=fuzzer,address,undefined)
foreach(target config override batch csv trajectory)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE battswarm_fuzz_readers)
endforeach()
