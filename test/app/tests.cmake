# Script-driven tests of the program as a user meets it: the install to a prefix and the
# documented examples (docs/first_10_minutes.md, docs/scenarios.md).
add_test(NAME app_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/app/install_test.sh ${CMAKE_BINARY_DIR})
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME app_docs_examples
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test/app/docs_examples_test.py
                   --bin $<TARGET_FILE_DIR:spinesim> --work ${CMAKE_BINARY_DIR}/test_docs_examples)
  set_tests_properties(app_docs_examples PROPERTIES TIMEOUT 900)
endif()
