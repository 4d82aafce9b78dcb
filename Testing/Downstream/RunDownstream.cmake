# ctest driver: install PostFX into a scratch prefix, then configure, build and
# run Testing/Downstream against it with find_package(PostFX); then run the
# installed programs and Python package as a user would, with no
# LD_LIBRARY_PATH (they must find PostFX's libraries through their RPATH) and
# the installed sample data.
foreach (var BUILD_DIR SOURCE_DIR WORK_DIR)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "${var} not set")
  endif ()
endforeach ()
file(REMOVE_RECURSE "${WORK_DIR}")
function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if (result)
    message(FATAL_ERROR "failed (${result}): ${ARGN}\n${out}")
  endif ()
  set(output "${out}" PARENT_SCOPE)
endfunction ()
# `run` with the library search path cleared.
function (run_installed)
  run("${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH ${ARGN})
  set(output "${output}" PARENT_SCOPE)
endfunction ()
run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
  "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/downstream")

set(prefix "${WORK_DIR}/prefix")
if (NOT EXAMPLES)
  return() # no programs and no sample data installed
endif ()
set(data "${prefix}/share/PostFX/data")
foreach (file meshes/bunny.ply volumes/headsq/quarter.1 LICENSE-vtk-data.txt)
  if (NOT EXISTS "${data}/${file}")
    message(FATAL_ERROR "the sample data was not installed: ${data}/${file} is missing")
  endif ()
endforeach ()
run_installed("${prefix}/bin/postfx-view" --size 64x48 --output "${WORK_DIR}/installed-default.png")
run_installed("${prefix}/bin/postfx-view" --input "${data}/meshes/cow.obj" --size 64x48
  --output "${WORK_DIR}/installed-cow.png")
foreach (image installed-default.png installed-cow.png)
  if (NOT EXISTS "${WORK_DIR}/${image}")
    message(FATAL_ERROR "the installed postfx-view wrote no ${image}")
  endif ()
endforeach ()
# The installed benchmark finds the installed data by itself (not the source tree's).
run_installed("${prefix}/bin/postfx-volume-bench" --size 64x48 --frames 1 --runs 1
  --output "${WORK_DIR}/volume-bench")
if (NOT output MATCHES "data from ${data}")
  message(FATAL_ERROR "the installed postfx-volume-bench did not read the installed data:\n${output}")
endif ()
if (PYTHON)
  run_installed("${CMAKE_COMMAND}" -E env "PYTHONPATH=${prefix}/${PYTHON_DESTINATION}"
    "${PYTHON}" -c "import postfx\nprint(postfx.vtkPostFXSSAOPass().GetClassName())")
  if (NOT output MATCHES "vtkPostFXSSAOPass")
    message(FATAL_ERROR "the installed Python package did not import:\n${output}")
  endif ()
endif ()
