cmake_minimum_required(VERSION 3.16)
project(spinesim VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -O2 without -DNDEBUG: Debian's Simbody 3.7 was built without NDEBUG, and some of its headers
# change with it -- a model built with -DNDEBUG crashes inside realizeTopology (measured here).
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
# Warnings on; Simbody's Xml.h uses std::iterator (deprecated in C++17), silence only that.
add_compile_options(-Wall -Wextra -Wno-deprecated-declarations -Wno-unused-parameter)

find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED CONFIG)
find_package(Catch2 2 REQUIRED CONFIG)

# Where the program finds data/ when no --data option is given.
set(SPINE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(SPINE_SCRIPTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/scripts")

# anthropometry: subject -> segments; plain C++, no Simbody types.
file(GLOB ANTHRO_SOURCES CONFIGURE_DEPENDS anthropometry/*.cpp)
add_library(spine_anthropometry STATIC ${ANTHRO_SOURCES})
target_include_directories(spine_anthropometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# forces: constitutive laws (pure functions) and the Simbody force elements.
file(GLOB FORCES_SOURCES CONFIGURE_DEPENDS forces/*.cpp)
add_library(spine_forces STATIC ${FORCES_SOURCES})
target_include_directories(spine_forces PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spine_forces PUBLIC ${Simbody_LIBRARIES} Eigen3::Eigen)

# app: scenario reading, model building, simulation, output (everything but main).
file(GLOB APP_SOURCES CONFIGURE_DEPENDS app/*/*.cpp)
add_library(spine_app STATIC ${APP_SOURCES})
target_include_directories(spine_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(spine_app PUBLIC
  SPINE_DATA_DIR="${SPINE_DATA_DIR}" SPINE_SCRIPTS_DIR="${SPINE_SCRIPTS_DIR}")
# The program version in run.json: the project version and `git describe` at configure time.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE SPINE_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set_property(SOURCE app/output/run_info.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             SPINE_VERSION="${PROJECT_VERSION}" SPINE_GIT_DESCRIBE="${SPINE_GIT_DESCRIBE}")

# SUNDIALS' CVODE (Debian libsundials-dev) for the cvode integrator, linked statically with its
# symbols kept out of the executables' dynamic symbol table: libSimTKmath exports its own, older
# SUNDIALS vector functions under the same names (N_VClone, ...), and the dynamic linker would
# otherwise let one copy serve both CVODE and Simbody's CPodes.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h)
find_library(SUNDIALS_CVODE_LIBRARY libsundials_cvode.a)
find_library(SUNDIALS_NVECSERIAL_LIBRARY libsundials_nvecserial.a)
if(NOT SUNDIALS_INCLUDE_DIR OR NOT SUNDIALS_CVODE_LIBRARY OR NOT SUNDIALS_NVECSERIAL_LIBRARY)
  message(FATAL_ERROR "SUNDIALS CVODE not found: install libsundials-dev (scripts/install_deps.sh)")
endif()
target_include_directories(spine_app PUBLIC ${SUNDIALS_INCLUDE_DIR})
# Order matters: the archives before Simbody's libraries, or the linker takes the SUNDIALS names
# from libSimTKmath.
target_link_libraries(spine_app PUBLIC ${SUNDIALS_NVECSERIAL_LIBRARY} ${SUNDIALS_CVODE_LIBRARY} m
                      spine_forces spine_anthropometry tinyxml2::tinyxml2 ${Simbody_LIBRARIES})
target_link_options(spine_app INTERFACE "LINKER:--exclude-libs,libsundials_cvode.a:libsundials_nvecserial.a")

add_executable(spinesim app/main.cpp)
target_link_libraries(spinesim PRIVATE spine_app)

# Tests: test/ mirrors the source folders. Unit tests are fast; test/validation runs scenarios.
enable_testing()
include(Catch)
file(GLOB_RECURSE UNIT_TEST_SOURCES CONFIGURE_DEPENDS
  test/anthropometry/*_test.cpp test/forces/*_test.cpp test/app/*_test.cpp)
add_executable(spine_unit_tests ${UNIT_TEST_SOURCES})
target_link_libraries(spine_unit_tests PRIVATE Catch2::Catch2WithMain spine_app)
target_compile_definitions(spine_unit_tests PRIVATE SPINESIM_EXE="$<TARGET_FILE:spinesim>")
add_dependencies(spine_unit_tests spinesim)   # test/app/cli_test.cpp runs the executable
catch_discover_tests(spine_unit_tests TEST_PREFIX "unit: ")

file(GLOB VALIDATION_TEST_SOURCES CONFIGURE_DEPENDS test/validation/*_test.cpp)
if(VALIDATION_TEST_SOURCES)
  add_executable(spine_validation_tests ${VALIDATION_TEST_SOURCES})
  target_link_libraries(spine_validation_tests PRIVATE Catch2::Catch2WithMain spine_app)
  target_compile_definitions(spine_validation_tests PRIVATE SPINESIM_EXE="$<TARGET_FILE:spinesim>")
  add_dependencies(spine_validation_tests spinesim)
  catch_discover_tests(spine_validation_tests TEST_PREFIX "validation: " PROPERTIES LABELS validation)
endif()

# Tests outside Catch2: the browser tests (headless Chromium), the run-folder reproduction, the
# documented examples and the install (test/app/tests.cmake).
include(test/browser/tests.cmake)
include(test/app/tests.cmake)

# cmake --install build --prefix P: P/bin/spinesim finds P/share/spinesim/{data,scripts}
# (app/cli/install_paths.h).
install(TARGETS spinesim RUNTIME DESTINATION bin)
install(DIRECTORY data/ DESTINATION share/spinesim/data)
install(DIRECTORY scripts/ DESTINATION share/spinesim/scripts FILES_MATCHING PATTERN "*.py" PATTERN "*.html")
install(DIRECTORY docs/ DESTINATION share/doc/spinesim)
