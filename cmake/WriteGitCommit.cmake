# Run at every build (cmake -P, from framework/CMakeLists.txt), not only at configure time: the
# commit compiled into thicket is the one its sources were built from, even after new commits
# in an already configured build tree. Writes OUTPUT only when the commit changed, so an
# unchanged tree rebuilds nothing.
#   cmake -DSOURCE_DIR=<repo> -DOUTPUT=<file.cpp> -P WriteGitCommit.cmake
set(commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE head OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    set(commit ${head})
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no
                    WORKING_DIRECTORY ${SOURCE_DIR}
                    OUTPUT_VARIABLE dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(dirty)
      string(APPEND commit "-dirty")
    endif()
  endif()
endif()
set(text "// Generated at build time by cmake/WriteGitCommit.cmake.\n#include \"thicket/framework/version.hpp\"\n\nnamespace thicket {\nconst char* git_commit() { return \"${commit}\"; }\n}  // namespace thicket\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
