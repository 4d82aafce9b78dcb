# ctest driver: install PostFX into a scratch prefix, then configure, build and
# run Testing/Downstream against it with find_package(PostFX).
foreach (var BUILD_DIR SOURCE_DIR WORK_DIR)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "${var} not set")
  endif ()
endforeach ()
file(REMOVE_RECURSE "${WORK_DIR}")
function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if (result)
    message(FATAL_ERROR "failed (${result}): ${ARGN}")
  endif ()
endfunction ()
run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
  "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/downstream")
