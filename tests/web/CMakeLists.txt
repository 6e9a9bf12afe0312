# The viewer and the webcam page in a real browser (Debian's chromium driven by playwright-core
# from npm): tests/web/browser_test.mjs. Skipped, with the reason, where chromium, node or the npm
# packages are missing (./kw sets them up). Serial: it paces a real-time loop and a browser.
find_program(KW_NODE node)
if(KW_NODE)
  add_test(NAME web.browser
           COMMAND ${KW_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs
                   --binary $<TARGET_FILE:kinectwalker>)
  set_tests_properties(web.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
else()
  add_test(NAME web.browser COMMAND ${CMAKE_COMMAND} -E echo "SKIP: node is missing (./kw sets it up)")
  set_tests_properties(web.browser PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP")
endif()
