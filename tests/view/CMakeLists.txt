# tests/view: `battswarm view`. The CLI and page checks are gtest through the real binary; the
# browser tests (label `browser`) load a real run's page in Debian's headless Chromium through
# puppeteer-core, and are skipped (exit 77) with the reason where Chromium, node, puppeteer-core
# or three.js is missing.
battswarm_test_dir(view_tests battswarm_app NEEDS_BINARY)
if(BATTSWARM_NODE)
  add_test(NAME ViewBrowser.PageInHeadlessChromium
           COMMAND ${BATTSWARM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/view_browser_test.mjs $<TARGET_FILE:battswarm>
                   ${PROJECT_SOURCE_DIR} ${BATTSWARM_VIEWER_NPM_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
else()
  add_test(NAME ViewBrowser.PageInHeadlessChromium
           COMMAND sh -c "echo 'SKIP: no node found at configure time (scripts/install-deps.sh installs nodejs)'; exit 77")
endif()
set_tests_properties(ViewBrowser.PageInHeadlessChromium PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 600)
