# The PostFX ParaView plugin (PostFXParaView), built against ParaView 5.11 and
# the VTK it bundles (9.2), from the same RenderPasses sources as the VTK 9.1
# build. Configured from the top-level CMakeLists.txt with
# -DPOSTFX_BUILD_PARAVIEW_PLUGIN=ON (scripts/build-paraview-plugin.sh), which
# then builds nothing else: one CMake project cannot hold two VTKs.
# ParaView's VTK exports VTK::Python, which links Python3::Module.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# Only what the plugin links: finding all of ParaView would also need Qt's CMake files.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)
find_package(glm REQUIRED)
# ParaView's VTK ships the same shader-embedding helper as VTK 9.1.
include("${ParaView_DIR}/vtk/vtkEncodeString.cmake")

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  postfx_plugins
  ENABLE_BY_DEFAULT ON)

paraview_plugin_build(
  PLUGINS              ${postfx_plugins}
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  AUTOLOAD             PostFXParaView)
