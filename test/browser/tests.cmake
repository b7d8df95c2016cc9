# Browser tests in headless Chromium (test/browser/*.py). Exit code 77 = chromium is not
# installed: CTest then reports the test as skipped, not passed.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME browser_viewer
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/browser/viewer_test.py
                   --spinesim $<TARGET_FILE:spinesim> --work ${CMAKE_BINARY_DIR}/test_browser/viewer)
  set_tests_properties(browser_viewer
                       PROPERTIES SKIP_RETURN_CODE 77 LABELS browser TIMEOUT 600)
endif()
if(Python3_FOUND)
  add_test(NAME browser_report
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/browser/report_test.py
                   --work ${CMAKE_BINARY_DIR}/test_browser/report)
  set_tests_properties(browser_report PROPERTIES SKIP_RETURN_CODE 77 LABELS browser TIMEOUT 600)
endif()
