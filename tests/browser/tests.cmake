# The map explorer page in headless chromium (puppeteer-core). Skipped, with the reason, when
# chromium or tests/browser/node_modules is missing. Screenshots: test-out/browser/*.png.
add_test(NAME map_page_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh $<TARGET_FILE:drft> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/test-out/browser)
set_tests_properties(map_page_browser PROPERTIES LABELS browser TIMEOUT 300 SKIP_RETURN_CODE 77)
