add_subdirectory(Cxx)
add_subdirectory(Unit)
if (POSTFX_BUILD_EXAMPLES)
  add_subdirectory(Viewer)
endif ()

# find_package(PostFX) from an installed tree works for a downstream project.
add_test(NAME PostFX.DownstreamFindPackage
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Downstream
    -DWORK_DIR=${CMAKE_BINARY_DIR}/downstream-test
    "-DPYTHON=$<$<BOOL:${POSTFX_WRAP_PYTHON}>:${Python3_EXECUTABLE}>"
    "-DPYTHON_DESTINATION=${POSTFX_PYTHON_DESTINATION}"
    "-DEXAMPLES=${POSTFX_BUILD_EXAMPLES}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/Downstream/RunDownstream.cmake)
set_tests_properties(PostFX.DownstreamFindPackage PROPERTIES LABELS "install" TIMEOUT 600)

# scripts/install-deps.sh, as root and with sudo, on Debian 12 and 13, against
# stub package tools: the install path a fresh machine takes and CI never does.
add_test(NAME PostFX.Scripts.InstallDeps
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Scripts/TestInstallDeps.sh")
set_tests_properties(PostFX.Scripts.InstallDeps PROPERTIES LABELS "setup")
# scripts/with-xvfb.sh, which the README's commands render under.
add_test(NAME PostFX.Scripts.WithXvfb
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Scripts/TestWithXvfb.sh")
set_tests_properties(PostFX.Scripts.WithXvfb PROPERTIES LABELS "setup")

# The pip distribution vtk-postfx and postfx.pyvista: a fresh venv, pip install of
# this tree, pytest (docs/python.md). Skipped (77) without PyPI or a VTK wheel SDK.
add_test(NAME PostFX.Python.pip
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Python/pip/run-pip-tests.sh"
    "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/pip")
set_tests_properties(PostFX.Python.pip PROPERTIES
  LABELS "python" SKIP_RETURN_CODE 77 TIMEOUT 1800 RUN_SERIAL ON)

# The Python package works: the chain built and read back from Python.
if (POSTFX_WRAP_PYTHON)
  add_test(NAME PostFX.Python.TestPostFXFromPython
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPostFXFromPython.py")
  set_tests_properties(PostFX.Python.TestPostFXFromPython PROPERTIES
    LABELS "python;render"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${POSTFX_PYTHON_DESTINATION}")
endif ()

# postfx-bench --quick runs end to end (a smoke test, not a timing test).
if (POSTFX_BUILD_EXAMPLES)
  add_test(NAME PostFX.BenchQuick
    COMMAND "${CMAKE_COMMAND}" "-DBENCH=$<TARGET_FILE:postfx-bench>"
      "-DOUT=${CMAKE_BINARY_DIR}/Testing/Temporary/bench-quick"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/Bench/RunBenchQuick.cmake")
  set_tests_properties(PostFX.BenchQuick PROPERTIES LABELS "bench" TIMEOUT 600)
  # postfx-bench --profile --quick: the per-stage profile's files and columns.
  add_test(NAME PostFX.BenchProfileQuick
    COMMAND "${CMAKE_COMMAND}" "-DBENCH=$<TARGET_FILE:postfx-bench>"
      "-DOUT=${CMAKE_BINARY_DIR}/Testing/Temporary/bench-profile-quick"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/Bench/RunBenchProfileQuick.cmake")
  set_tests_properties(PostFX.BenchProfileQuick PROPERTIES LABELS "bench" TIMEOUT 600)
endif ()

# The ParaView plugin's tests (label "paraview"): they run Debian's ParaView
# 5.11 or 5.13 (pvbatch, pvserver, pvpython) with the plugin that
# scripts/build-paraview-plugin.sh builds (scripts/test.sh does, first).
find_program(POSTFX_PVBATCH NAMES pvbatch${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR} pvbatch)
if (POSTFX_PVBATCH)
  foreach (mode IN ITEMS ranks background client-server properties volume)
    add_test(NAME PostFX.ParaView.${mode}
      COMMAND bash "${CMAKE_SOURCE_DIR}/Testing/ParaView/run_paraview_tests.sh" ${mode}
              "${CMAKE_BINARY_DIR}/Testing/ParaView")
    # One at a time: they share the output folder and up to 4 MPI ranks.
    set_tests_properties(PostFX.ParaView.${mode} PROPERTIES
      LABELS paraview TIMEOUT 900 RESOURCE_LOCK paraview)
  endforeach ()
endif ()
