# The usage text is written once (postfx-view's PrintUsage); README.md and
# docs/user-guide.md quote it. This fails when a quote no longer matches.
execute_process(COMMAND "${VIEWER}" --help RESULT_VARIABLE rc OUTPUT_VARIABLE usage)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "postfx-view --help: exit code ${rc}")
endif ()
foreach (doc IN LISTS DOCS)
  file(READ "${doc}" text)
  string(FIND "${text}" "${usage}" at)
  if (at LESS 0)
    message(FATAL_ERROR "${doc} does not quote postfx-view --help as it is now:\n${usage}")
  endif ()
endforeach ()
message(STATUS "the usage quotes match postfx-view --help")
