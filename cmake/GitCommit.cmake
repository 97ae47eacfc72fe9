# Writes OUTPUT from INPUT (configure_file, @ONLY) with @ARMSIGHT_GIT_COMMIT@ = the commit of
# SOURCE_DIR (`git rev-parse HEAD`, plus "-dirty" when `git status --porcelain` lists anything),
# or "unknown" when SOURCE_DIR is not the top of a git checkout (a tarball, no git), and
# @ARMSIGHT_VERSION@ = VERSION. Run with `cmake -P` when CMake configures and before every build
# (tools/harness/CMakeLists.txt); configure_file rewrites OUTPUT only when its text changes, so
# a new commit recompiles that one file.
set(commit "unknown")
find_program(GIT_EXECUTABLE git)
if(GIT_EXECUTABLE)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} rev-parse --show-toplevel
                  OUTPUT_VARIABLE top RESULT_VARIABLE top_rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  # Only this project's own checkout: a source tree unpacked inside some other repository is not.
  if(top_rc EQUAL 0)
    file(REAL_PATH "${top}" top)
    file(REAL_PATH "${SOURCE_DIR}" src)
  endif()
  if(top_rc EQUAL 0 AND top STREQUAL src)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} rev-parse HEAD
                    OUTPUT_VARIABLE head RESULT_VARIABLE head_rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(head_rc EQUAL 0 AND head MATCHES "^[0-9a-f]+$")
      set(commit "${head}")
      execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} status --porcelain
                      OUTPUT_VARIABLE changes RESULT_VARIABLE status_rc ERROR_QUIET)
      if(NOT status_rc EQUAL 0 OR NOT changes STREQUAL "")
        string(APPEND commit "-dirty")
      endif()
    endif()
  endif()
endif()
set(ARMSIGHT_GIT_COMMIT "${commit}")
set(ARMSIGHT_VERSION "${VERSION}")
configure_file(${INPUT} ${OUTPUT} @ONLY)
