paraview_add_plugin(PostFXParaView
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION            "${PROJECT_VERSION}"
  MODULES            PostFX::RenderPasses PostFX::ParaViewViews
  MODULE_FILES       "${PROJECT_SOURCE_DIR}/RenderPasses/vtk.module"
                     "${CMAKE_CURRENT_SOURCE_DIR}/../Views/vtk.module"
  SERVER_MANAGER_XML PostFXRenderView.xml
  # The GUI help (a Qt help file) would need Qt's development files; the
  # documentation is docs/paraview.md.
  XML_DOCUMENTATION  OFF)
