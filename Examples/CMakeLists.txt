# The default procedural scene and image output, shared by the examples and tests.
add_library(PostFXDemoScene STATIC PostFXDemoScene.cxx PostFXImageWriter.cxx)
target_include_directories(PostFXDemoScene PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PostFXDemoScene
  PUBLIC  VTK::RenderingCore
  PRIVATE VTK::FiltersCore VTK::FiltersSources VTK::CommonDataModel PostFX_OpenImageIO)

add_executable(postfx-view postfx-view.cxx)
target_link_libraries(postfx-view PRIVATE
  PostFXDemoScene PostFX::RenderPasses
  VTK::IOPLY VTK::IOXML VTK::IOGeometry VTK::IOLegacy VTK::FiltersGeometry
  VTK::InteractionStyle VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS postfx-view MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
install(TARGETS postfx-view RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
