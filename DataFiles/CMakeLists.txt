# The mesh and volume readers, and the check of each format before VTK's reader
# sees a file. A static library, not a VTK module: the viewer, the benchmarks
# and the C++ tests read files with it, the Python package and the ParaView
# plugin do not, and nothing of it is installed.
add_library(PostFXDataFiles STATIC
  PostFXReadSupport.cxx PostFXReadText.cxx
  PostFXMeshReader.cxx PostFXMeshCheck.cxx PostFXPlyHeader.cxx PostFXPlyCheck.cxx
  PostFXStlCheck.cxx PostFXObjCheck.cxx PostFXLegacyFile.cxx PostFXLegacyScanner.cxx
  PostFXVolumeReader.cxx PostFXDataFileCheck.cxx PostFXMetaImageCheck.cxx PostFXNrrdCheck.cxx)
target_include_directories(PostFXDataFiles PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PostFXDataFiles
  PUBLIC  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE VTK::CommonMisc VTK::FiltersGeometry
          VTK::IOImage VTK::IOXML VTK::IOLegacy VTK::IOPLY VTK::IOGeometry)

if (POSTFX_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
