# relief --version: the project version and the git revision of the source tree, read at configure time
# ("unknown" without git or outside a checkout; re-run cmake to refresh it after a commit).
set(RELIEF_GIT_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE git_revision OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE git_result ERROR_QUIET)
  if(git_result EQUAL 0 AND NOT git_revision STREQUAL "")
    set(RELIEF_GIT_REVISION "${git_revision}")
  endif()
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/relief_version.h.in ${CMAKE_BINARY_DIR}/generated/app/relief_version.h @ONLY)
