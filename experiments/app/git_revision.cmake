# Writes OUTPUT = `#define RITSTAR_GIT_REVISION "<short hash>[-dirty]"`, rewriting the file only when
# the text changes. Run at every build (not at configure time), so the revision that metadata.yaml
# reports is the one the binary was built from; "-dirty" marks tracked files changed since it.
# usage: cmake -DSOURCE_DIR=... -DOUTPUT=... -P git_revision.cmake
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR NOT revision)
  set(revision "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD -- WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE dirty ERROR_QUIET)
  if(NOT dirty EQUAL 0)
    set(revision "${revision}-dirty")
  endif()
endif()
set(text "#define RITSTAR_GIT_REVISION \"${revision}\"\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUTPUT} "${text}")
endif()
