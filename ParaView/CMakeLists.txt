# The PostFX ParaView plugin (PostFXParaView), built against ParaView 5.11 or
# 5.13 and the VTK it bundles (9.2, 9.3), from the same RenderPasses sources
# as the VTK build. Configured from the top-level CMakeLists.txt with
# -DPOSTFX_BUILD_PARAVIEW_PLUGIN=ON (scripts/build-paraview-plugin.sh), which
# then builds nothing else: one CMake project cannot hold two VTKs.
# ParaView's VTK exports VTK::Python, which links Python3::Module.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# Only what the plugin links: finding all of ParaView would also need Qt's CMake files.
# No version in the call: ParaView's version file accepts only its own minor.
find_package(ParaView REQUIRED COMPONENTS RemotingViews)
if (ParaView_VERSION VERSION_LESS 5.11)
  message(FATAL_ERROR "PostFXParaView needs ParaView 5.11 or later, found ${ParaView_VERSION}")
endif ()
message(STATUS "PostFXParaView: ParaView ${ParaView_VERSION}")
find_package(glm REQUIRED)
# Debian 13's ParaView 5.13 exports its VTK's hdf5 and netcdf modules linking
# names that its CMake files never define (hdf5::hdf5, hdf5::hdf5_hl,
# NetCDF::NetCDF). The plugin calls neither library, and ParaView's libraries
# already link the builds they need (HDF5's MPI flavour): empty targets of
# those names satisfy CMake without linking a second HDF5 into the plugin.
foreach (vtk_module IN ITEMS VTK::hdf5 VTK::netcdf)
  if (TARGET ${vtk_module})
    get_target_property(links ${vtk_module} INTERFACE_LINK_LIBRARIES)
    foreach (name IN LISTS links)
      if (name MATCHES "^[A-Za-z0-9_]+::[A-Za-z0-9_]+$" AND NOT TARGET ${name})
        add_library(${name} INTERFACE IMPORTED)
      endif ()
    endforeach ()
  endif ()
endforeach ()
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
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  AUTOLOAD             PostFXParaView)
