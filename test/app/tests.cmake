# Script-driven tests of the program as a user meets it: the install to a prefix and the
# documented examples (docs/first_10_minutes.md, docs/scenarios.md).
add_test(NAME app_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/app/install_test.sh ${CMAKE_BINARY_DIR})
