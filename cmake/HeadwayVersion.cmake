# SPDX-License-Identifier: GPL-3.0-or-later
# The build's identity: CMake's project version and, at configure time, the git commit it is built
# from ("unknown" outside git). Writes <build>/generated/include/headway/version.hpp, used through the
# interface library headway_version. A new commit or checkout re-runs the configure step (the git
# HEAD log is a configure dependency), so the commit is the one built; uncommitted edits are not marked.
set(HEADWAY_GIT_COMMIT "unknown")
set(HEADWAY_GIT_DESCRIBE "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse HEAD
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" RESULT_VARIABLE git_status
                  OUTPUT_VARIABLE git_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(git_status EQUAL 0 AND git_commit MATCHES "^[0-9a-f]+$")
    set(HEADWAY_GIT_COMMIT "${git_commit}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" describe --tags --always --abbrev=12
                    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                    OUTPUT_VARIABLE git_describe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(git_describe)
      set(HEADWAY_GIT_DESCRIBE "${git_describe}")
    endif()
    execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --absolute-git-dir
                    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                    OUTPUT_VARIABLE git_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(EXISTS "${git_dir}/logs/HEAD")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${git_dir}/logs/HEAD")
    endif()
    if(EXISTS "${git_dir}/HEAD")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${git_dir}/HEAD")
    endif()
  endif()
endif()
message(STATUS "Headway ${PROJECT_VERSION}, git ${HEADWAY_GIT_DESCRIBE} (commit ${HEADWAY_GIT_COMMIT})")

set(HEADWAY_GENERATED_INCLUDE_DIR "${PROJECT_BINARY_DIR}/generated/include")
configure_file("${CMAKE_CURRENT_LIST_DIR}/templates/version.hpp.in"
               "${HEADWAY_GENERATED_INCLUDE_DIR}/headway/version.hpp" @ONLY)
add_library(headway_version INTERFACE)
target_include_directories(headway_version INTERFACE "${HEADWAY_GENERATED_INCLUDE_DIR}")
