# What the postfx-bench smoke tests (RunBench*.cmake, run with -DBENCH and -DOUT) share.

# postfx-bench FLAGS... --output OUT; a failure ends the test with what it printed.
function(postfx_bench_run)
  execute_process(COMMAND "${BENCH}" ${ARGN} --output "${OUT}" RESULT_VARIABLE rc
    OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (rc)
    string(REPLACE ";" " " flags "${ARGN}")
    message(FATAL_ERROR "postfx-bench ${flags} failed (${rc}):\n${out}${err}")
  endif ()
endfunction ()

# The lines of OUT/CSV into LINES_VAR; with HEADER, the first line must be it.
function(postfx_bench_read_csv csv lines_var)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "HEADER" "")
  file(STRINGS "${OUT}/${csv}" lines)
  list(GET lines 0 header)
  if (DEFINED arg_HEADER AND NOT header STREQUAL arg_HEADER)
    message(FATAL_ERROR "${csv} has the header '${header}'")
  endif ()
  set(${lines_var} "${lines}" PARENT_SCOPE)
endfunction ()

# Each of FILES... must be in OUT.
function(postfx_bench_require_files)
  foreach (file IN LISTS ARGN)
    if (NOT EXISTS "${OUT}/${file}")
      message(FATAL_ERROR "postfx-bench did not write ${file}")
    endif ()
  endforeach ()
endfunction ()
