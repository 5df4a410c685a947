# Runs npm ci in NPM_DIR (a copy of viewer/package.json and its lock file); on failure, says how
# to build without the viewer instead of leaving only npm's own output.
execute_process(COMMAND ${NPM} ci --no-audit --no-fund --loglevel=error WORKING_DIRECTORY ${NPM_DIR} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "npm ci failed in ${NPM_DIR} (exit ${rc}; no access to the npm registry?): battswarm view "
                      "needs three.js from it; configure with -DBATTSWARM_VIEWER=OFF to build everything else without it")
endif()
