# viewer: the page `battswarm view` writes. npm ci installs the pinned three.js (and esbuild,
# puppeteer-core for the browser tests) into the build tree; esbuild bundles app.js with the parts
# of three it uses; the bundle and page.html are baked into the binary, so a copied binary needs
# no data folder. Without npm or node the rest of battswarm builds, and `view` says how to get it.
option(BATTSWARM_VIEWER "Build battswarm view's page with three.js from npm (off: view is unavailable)" ON)

file(READ ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json _viewer_lock)
string(JSON BATTSWARM_THREE_PINNED GET "${_viewer_lock}" packages node_modules/three version)

find_program(BATTSWARM_NPM npm)
find_program(BATTSWARM_NODE node)
set(VIEWER_NPM_DIR ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(VIEWER_BUNDLE ${CMAKE_CURRENT_BINARY_DIR}/app.bundle.js)
set(VIEWER_PAGE ${CMAKE_CURRENT_SOURCE_DIR}/page.html)
if(BATTSWARM_VIEWER AND BATTSWARM_NPM AND BATTSWARM_NODE)
  set(BATTSWARM_THREE_VERSION ${BATTSWARM_THREE_PINNED})
  set(VIEWER_HAVE_THREE 1)
  message(STATUS "battswarm view: three.js ${BATTSWARM_THREE_VERSION} via npm ci into ${VIEWER_NPM_DIR}")
  # npm ci installs exactly the committed lock file; it reruns only when that changes
  add_custom_command(
    OUTPUT ${VIEWER_NPM_DIR}/node_modules/.package-lock.json
    COMMAND ${CMAKE_COMMAND} -E make_directory ${VIEWER_NPM_DIR}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
            ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${VIEWER_NPM_DIR}
    COMMAND ${CMAKE_COMMAND} -DNPM=${BATTSWARM_NPM} -DNPM_DIR=${VIEWER_NPM_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/npm_ci.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
            ${CMAKE_CURRENT_SOURCE_DIR}/npm_ci.cmake
    COMMENT "npm ci: three.js ${BATTSWARM_THREE_VERSION}, esbuild, puppeteer-core into the build tree"
    VERBATIM)
  # one minified script: app.js and the parts of three.js it imports (the whole library is 2 MB)
  add_custom_command(
    OUTPUT ${VIEWER_BUNDLE}
    COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${VIEWER_NPM_DIR}/node_modules
            ${VIEWER_NPM_DIR}/node_modules/.bin/esbuild ${CMAKE_CURRENT_SOURCE_DIR}/app.js --bundle
            --minify --format=iife --target=es2020 --legal-comments=eof --log-level=warning
            --outfile=${VIEWER_BUNDLE}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app.js ${VIEWER_NPM_DIR}/node_modules/.package-lock.json
    COMMENT "esbuild: the viewer's script with three.js"
    VERBATIM)
  set(VIEWER_ASSET_DEPENDS ${VIEWER_BUNDLE} ${VIEWER_PAGE})
else()
  set(BATTSWARM_THREE_VERSION "")
  set(VIEWER_HAVE_THREE 0)
  set(VIEWER_BUNDLE "")
  set(VIEWER_ASSET_DEPENDS ${VIEWER_PAGE})
  message(STATUS "battswarm view: unavailable (BATTSWARM_VIEWER=${BATTSWARM_VIEWER}, npm: ${BATTSWARM_NPM}, node: ${BATTSWARM_NODE})")
endif()
set(BATTSWARM_VIEWER_NPM_DIR ${VIEWER_NPM_DIR} PARENT_SCOPE)
set(BATTSWARM_VIEWER_HAVE_THREE ${VIEWER_HAVE_THREE} PARENT_SCOPE)

configure_file(${CMAKE_CURRENT_SOURCE_DIR}/assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp @ONLY)
file(WRITE ${PROJECT_BINARY_DIR}/generated/battswarm_three.h.in
     "#pragma once\n// three.js in battswarm view's page: the version pinned by viewer/package-lock.json, empty without npm\n#define BATTSWARM_THREE_VERSION \"${BATTSWARM_THREE_VERSION}\"\n")
configure_file(${PROJECT_BINARY_DIR}/generated/battswarm_three.h.in ${PROJECT_BINARY_DIR}/generated/battswarm_three.h COPYONLY)

add_library(battswarm_viewer STATIC view_page.cpp ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp)
# the assets are .incbin'd: the object is rebuilt whenever the bundle or the page changes
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/assets.cpp PROPERTIES OBJECT_DEPENDS "${VIEWER_ASSET_DEPENDS}")
target_link_libraries(battswarm_viewer PUBLIC battswarm_sim battswarm_analysis)
