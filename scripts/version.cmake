# Writes battswarm_version.h with the version, git commit and dirty flag; rewrites only on change.
# Dirty: a tracked file differs from the commit, or a file not in git lies where the binary's
# sources are globbed from (a new app/x.cpp is compiled in, so the commit alone does not name the code).
execute_process(COMMAND git -C ${SRC} rev-parse HEAD OUTPUT_VARIABLE COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git -C ${SRC} status --porcelain --untracked-files=no OUTPUT_VARIABLE STATUS ERROR_QUIET)
execute_process(COMMAND git -C ${SRC} status --porcelain --untracked-files=all -- app analysis include render sim viewer
                OUTPUT_VARIABLE UNTRACKED ERROR_QUIET)
if(NOT COMMIT)
  set(COMMIT "unknown")
endif()
if(STATUS OR UNTRACKED)
  set(DIRTY "true")
else()
  set(DIRTY "false")
endif()
set(TEXT "#pragma once\n#define BATTSWARM_VERSION \"${VERSION}\"\n#define BATTSWARM_GIT_COMMIT \"${COMMIT}\"\n#define BATTSWARM_GIT_DIRTY ${DIRTY}\n")
if(EXISTS ${OUT})
  file(READ ${OUT} OLD)
endif()
if(NOT "${OLD}" STREQUAL "${TEXT}")
  file(WRITE ${OUT} "${TEXT}")
endif()
