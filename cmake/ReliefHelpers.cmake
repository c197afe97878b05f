# relief_add_library(NAME SOURCES... [DEPS ...]): a Relief library with our warnings.
function(relief_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  # Sources include "lib/file.h" from the repository root; installed headers keep that form under
  # include/relief/ (cmake/ReliefInstall.cmake).
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/relief>)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE $<BUILD_INTERFACE:relief_warnings>)
endfunction()

# relief_add_test(NAME SOURCES... [DEPS ...] [LABELS ...]): a GoogleTest binary, its cases discovered by ctest.
function(relief_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} relief_test_support GTest::gtest_main relief_warnings)
  # gtest_discover_tests flattens list-valued properties, so several labels become one joined by '-'
  # ("gl-golden"); `ctest -L` takes a regex, so -L gl and -L golden both select it.
  list(JOIN ARG_LABELS "-" labels)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}")
endfunction()
