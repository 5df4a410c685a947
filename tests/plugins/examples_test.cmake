# The steps of docs/extending.md, run as a user runs them: build the example plugins with their
# own CMakeLists against the in-tree headers and against installed ones, then run both in a
# small batch beside a built-in method through the real binary.
# -DSOURCE=battswarm source tree -DBUILD=its build folder -DWORK=scratch folder -DGENERATOR=...
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# 1. against the source tree's include/
run(${CMAKE_COMMAND} -S ${SOURCE}/examples/plugins -B ${WORK}/build -G "${GENERATOR}"
    -DBATTSWARM_INCLUDE_DIR=${SOURCE}/include)
run(${CMAKE_COMMAND} --build ${WORK}/build)

# 2. against an installed battswarm: `cmake --install`, then its include/ and its bin/battswarm
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
set(BINARY ${WORK}/prefix/bin/battswarm)
run(${CMAKE_COMMAND} -S ${SOURCE}/examples/plugins -B ${WORK}/build-installed -G "${GENERATOR}"
    -DBATTSWARM_INCLUDE_DIR=${WORK}/prefix/include)
run(${CMAKE_COMMAND} --build ${WORK}/build-installed)

# the installed program draws with the installed media module (PREFIX/lib/battswarm)
run(${CMAKE_COMMAND} -E env LD_DEBUG=libs ${BINARY} run ${SOURCE}/configs/paper.yaml swarm.size=4 stop.time_limit_s=2
    render.video=true -o ${WORK}/video -q)
if(NOT last_output MATCHES "init: ${WORK}/prefix/lib/battswarm/libbattswarm_media.so" OR NOT EXISTS ${WORK}/video/video.mp4)
  message(FATAL_ERROR "the installed battswarm did not render with ${WORK}/prefix/lib/battswarm/libbattswarm_media.so")
endif()

# 3. a small batch: baseline, fixed_threshold (as baseline's thresholds) and the bandit
file(WRITE ${WORK}/plugins.yaml "name: plugins
run:
  swarm: {size: 4}
  stop: {time_limit_s: 300}
  output: {timeseries: false}
sweep:
  method:
    - baseline
    - {plugin: build/libfixed_threshold.so, name: fixed_threshold, params: {EL: 0.3, C: 0.7}}
    - {plugin: build-installed/libbandit_threshold.so, name: bandit_threshold, params: {epsilon: 0.2}}
seeds: 2
")
run(${BINARY} check ${WORK}/plugins.yaml)
run(${BINARY} show --keys ${WORK}/plugins.yaml)
run(${BINARY} batch ${WORK}/plugins.yaml -o ${WORK}/out -j 2)
file(READ ${WORK}/out/runs.csv runs)
string(REGEX MATCHALL "\n[^\n]*,ok," ok_rows "${runs}")
list(LENGTH ok_rows n_ok)
if(NOT n_ok EQUAL 6)
  message(FATAL_ERROR "expected 6 ok runs in runs.csv, got ${n_ok}:\n${runs}")
endif()
foreach(m baseline fixed_threshold bandit_threshold)
  if(NOT runs MATCHES ",${m},")
    message(FATAL_ERROR "runs.csv has no ${m} run:\n${runs}")
  endif()
endforeach()
# fixed_threshold with baseline's thresholds is baseline: the same rounds, byte for byte
foreach(seed 0 1)
  file(READ ${WORK}/out/runs/method=baseline,seed=${seed}/rounds.csv a)
  file(READ ${WORK}/out/runs/method=fixed_threshold,seed=${seed}/rounds.csv b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "fixed_threshold (EL 0.3, C 0.7) differs from baseline at seed ${seed}")
  endif()
endforeach()
# the run records the plugin it ran
file(READ ${WORK}/out/runs/method=bandit_threshold,seed=0/provenance.json prov)
if(NOT prov MATCHES "\"plugin\": {\"method\": \"bandit_threshold\", \"path\": \"[^\"]*libbandit_threshold.so\", \"sha256\": \"[0-9a-f]+\", \"version\": \"1.0.0\"}")
  message(FATAL_ERROR "provenance.json does not record the plugin:\n${prov}")
endif()
message(STATUS "examples built and ran: ${n_ok} runs ok")
