# The default procedural scene, the volume scene, image output and the sample
# data's location, shared by the examples and tests. The readers of the sample
# data are PostFXDataFiles (DataFiles/).
add_library(PostFXDemoScene STATIC
  PostFXBounds.cxx PostFXDataRoot.cxx PostFXDemoScene.cxx PostFXImageWriter.cxx
  PostFXVolumeScene.cxx)
target_include_directories(PostFXDemoScene PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# The sample data: Testing/Data in the source tree, share/PostFX/data when
# installed (found from the executable's own folder, see PostFXDataRoot.h).
set(postfx_data_install_dir "${CMAKE_INSTALL_DATADIR}/PostFX/data")
file(RELATIVE_PATH postfx_data_from_bin
  "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}" "${CMAKE_INSTALL_PREFIX}/${postfx_data_install_dir}")
target_compile_definitions(PostFXDemoScene PRIVATE
  "POSTFX_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Testing/Data\""
  "POSTFX_INSTALLED_DATA_FROM_BIN=\"${postfx_data_from_bin}\"")
install(DIRECTORY "${PROJECT_SOURCE_DIR}/Testing/Data/"
  DESTINATION "${postfx_data_install_dir}"
  PATTERN "Baseline" EXCLUDE)
target_link_libraries(PostFXDemoScene
  PUBLIC  VTK::RenderingCore VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  PRIVATE VTK::FiltersCore VTK::FiltersSources VTK::CommonDataModel PostFX_OpenImageIO)

add_executable(postfx-view postfx-view.cxx)
target_link_libraries(postfx-view PRIVATE
  PostFXDemoScene PostFXDataFiles PostFX::RenderPasses VTK::InteractionStyle VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS postfx-view MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)
install(TARGETS postfx-view RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# postfx-bench: AO time against error (vs the ray-traced reference), with
# vtkSSAOPass as the yardstick. A program, not a test: see docs/benchmarks.md.
vtk_encode_string(
  INPUT         "${CMAKE_CURRENT_SOURCE_DIR}/bench/PostFXBenchFloorFS.glsl"
  NAME          PostFXBenchFloorFS
  HEADER_OUTPUT bench_floor_header
  SOURCE_OUTPUT bench_floor_source)
add_executable(postfx-bench
  bench/postfx-bench.cxx
  bench/PostFXBenchAccuracy.cxx
  bench/PostFXBenchCameraPath.cxx
  bench/PostFXBenchConfigurations.cxx
  bench/PostFXBenchEffects.cxx
  bench/PostFXBenchPresetSearch.cxx
  bench/PostFXBenchProfile.cxx
  bench/PostFXBenchProgressive.cxx
  bench/PostFXBenchReport.cxx
  bench/PostFXBenchScenes.cxx
  bench/PostFXBenchSweep.cxx
  bench/PostFXBenchTiming.cxx
  bench/PostFXCharts.cxx
  bench/PostFXFloorPass.cxx
  bench/PostFXTimedPass.cxx
  "${bench_floor_source}")
target_include_directories(postfx-bench PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/bench" "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(postfx-bench PRIVATE
  PostFXDemoScene PostFXDataFiles PostFX::RenderPasses PostFX::Filters
  VTK::ChartsCore VTK::CommonColor VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingContextOpenGL2
  VTK::FiltersSources VTK::RenderingOpenGL2 VTK::glew VTK::opengl)
vtk_module_autoinit(TARGETS postfx-bench MODULES
  VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2)
install(TARGETS postfx-bench RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# postfx-volume-bench: the price of PostFX on a volume (CT head): plain, G-buffer
# capture, Horizon AO. A program, not a test: see docs/benchmarks/volumes.md.
add_executable(postfx-volume-bench
  bench/postfx-volume-bench.cxx
  bench/PostFXVolumeAccuracy.cxx
  bench/PostFXBenchTiming.cxx
  bench/PostFXCharts.cxx
  bench/PostFXFloorPass.cxx
  bench/PostFXTimedPass.cxx
  "${bench_floor_source}")
target_include_directories(postfx-volume-bench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/bench" "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(postfx-volume-bench PRIVATE
  PostFXDemoScene PostFXDataFiles PostFX::RenderPasses PostFX::Filters
  VTK::ChartsCore VTK::CommonColor VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingContextOpenGL2
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::glew VTK::opengl)
vtk_module_autoinit(TARGETS postfx-volume-bench MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingContextOpenGL2)
install(TARGETS postfx-volume-bench RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
