cmake_minimum_required(VERSION 3.16)
# C is enabled because Debian's VTK config references MPI::MPI_C.
project(PostFX VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
option(BUILD_SHARED_LIBS "Build PostFX as shared libraries" ON)
option(POSTFX_BUILD_TESTING "Build the PostFX tests" ON)
option(POSTFX_BUILD_EXAMPLES "Build postfx-view and postfx-bench" ON)
option(POSTFX_ENABLE_ASAN "Build with AddressSanitizer (for the sanitizer test run)" OFF)
if (POSTFX_ENABLE_ASAN)
  add_compile_options(-fsanitize=address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif ()

# The ParaView plugin is its own build (another VTK): see ParaView/CMakeLists.txt.
option(POSTFX_BUILD_PARAVIEW_PLUGIN "Build only the ParaView (5.11, 5.13) plugin, against ParaView's VTK" OFF)
if (POSTFX_BUILD_PARAVIEW_PLUGIN)
  find_package(MPI COMPONENTS C)
  add_subdirectory(ParaView)
  return()
endif ()

option(POSTFX_WRAP_PYTHON "Build the Python package 'postfx' (VTK's wrapping)" ON)
if (POSTFX_WRAP_PYTHON AND NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's VTK Python modules are built for the system interpreter; a python3
  # earlier on PATH (pyenv, venv) must not be picked instead.
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used for the wrapping")
endif ()

# Debian's VTK exports targets that link MPI::MPI_C; find it first.
find_package(MPI COMPONENTS C)
# The modules need the first list; the tests and examples the second (a VTK wheel
# SDK has only the first). The OpenGL loader is glew before VTK 9.4, glad after.
set(postfx_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath FiltersCore
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2)
if (POSTFX_BUILD_TESTING OR POSTFX_BUILD_EXAMPLES)
  list(APPEND postfx_vtk_components
    CommonMisc CommonTransforms
    FiltersSources FiltersGeneral FiltersGeometry FiltersModeling
    ImagingCore ImagingHybrid
    IOGeometry IOPLY IOXML IOLegacy IOImage
    InteractionStyle
    ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2
    TestingCore TestingRendering)
endif ()
find_package(VTK 9.1 REQUIRED COMPONENTS ${postfx_vtk_components}
  OPTIONAL_COMPONENTS glew glad opengl)
find_package(glm REQUIRED)
# Embree 4 (Debian 13) or 3 (Debian 12): the reference AO handles both
# (Filters/vtkPostFXAOTracing.h).
find_package(embree 4 QUIET)
if (NOT embree_FOUND)
  find_package(embree 3 REQUIRED)
endif ()
# OpenImageIO: Debian's exported OpenImageIOConfig lists /usr/include/opencv4 as
# an include directory, which only exists with libopencv-dev installed; finding
# the header and libraries directly avoids pulling in OpenCV.
# Only the examples and tests write images.
if (POSTFX_BUILD_TESTING OR POSTFX_BUILD_EXAMPLES)
  find_path(OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
  find_library(OIIO_LIBRARY OpenImageIO REQUIRED)
  find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
  add_library(PostFX_OpenImageIO INTERFACE)
  target_include_directories(PostFX_OpenImageIO INTERFACE "${OIIO_INCLUDE_DIR}")
  target_link_libraries(PostFX_OpenImageIO INTERFACE "${OIIO_LIBRARY}" "${OIIO_UTIL_LIBRARY}")
endif ()

# Shaders live in .glsl files and are embedded as C strings at build time.
include("${VTK_DIR}/vtkEncodeString.cmake")

# Installed executables and modules find PostFX's libraries relative to
# themselves (no LD_LIBRARY_PATH): bin/ -> lib/, lib/ -> lib/, and the Python
# package's folder -> lib/. VTK's own libraries are in the system's paths.
set(POSTFX_PYTHON_DESTINATION
  "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING "Where the postfx package installs")
file(RELATIVE_PATH postfx_lib_from_bin
  "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}" "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
file(RELATIVE_PATH postfx_lib_from_python
  "${CMAKE_INSTALL_PREFIX}/${POSTFX_PYTHON_DESTINATION}/postfx" "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/${postfx_lib_from_bin}" "$ORIGIN" "$ORIGIN/${postfx_lib_from_python}")
# In a wheel (pyproject.toml) VTK's libraries are the vtk wheel's, in vtkmodules/.
option(POSTFX_PYTHON_WHEEL "Build for the wheel vtk-postfx, beside the vtk wheel" OFF)
if (POSTFX_PYTHON_WHEEL)
  list(APPEND CMAKE_INSTALL_RPATH "$ORIGIN/../vtkmodules")
  # The manylinux vtk wheels are built with libstdc++'s pre-C++11 string ABI.
  if (CMAKE_SYSTEM_NAME STREQUAL "Linux")
    add_compile_definitions(_GLIBCXX_USE_CXX11_ABI=0)
  endif ()
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/RenderPasses/vtk.module"
                    "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES   PostFX::RenderPasses PostFX::Filters
  PROVIDES_MODULES  postfx_modules
  ENABLE_TESTS      OFF)

set(postfx_library_version VERSION "${PROJECT_VERSION}" SOVERSION "${PROJECT_VERSION_MAJOR}")
if (POSTFX_PYTHON_WHEEL)
  # A wheel keeps no symbolic links: one unversioned file per library, as VTK's.
  set(postfx_library_version)
endif ()
vtk_module_build(
  MODULES              ${postfx_modules}
  INSTALL_EXPORT       PostFX
  ARCHIVE_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  HEADERS_DESTINATION  "${CMAKE_INSTALL_INCLUDEDIR}/PostFX"
  CMAKE_DESTINATION    "${CMAKE_INSTALL_LIBDIR}/cmake/PostFX"
  ${postfx_library_version})

if (POSTFX_WRAP_PYTHON)
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  vtk_module_wrap_python(
    MODULES             ${postfx_modules}
    TARGET              PostFX::Python
    INSTALL_EXPORT      PostFXPython
    PYTHON_PACKAGE      "postfx"
    MODULE_DESTINATION  "${POSTFX_PYTHON_DESTINATION}"
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/PostFX"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC        OFF)
  # The package's __init__.py imports the wrapped modules (and VTK's they need).
  configure_file(Wrapping/Python/postfx/__init__.py
    "${CMAKE_BINARY_DIR}/${POSTFX_PYTHON_DESTINATION}/postfx/__init__.py" COPYONLY)
  install(FILES Wrapping/Python/postfx/__init__.py
    DESTINATION "${POSTFX_PYTHON_DESTINATION}/postfx")
endif ()

# Exported package: find_package(PostFX) then link PostFX::RenderPasses.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/PostFXConfig.cmake.in
  "${CMAKE_BINARY_DIR}/PostFXConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/PostFX")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/PostFXConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_BINARY_DIR}/PostFXConfig.cmake" "${CMAKE_BINARY_DIR}/PostFXConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/PostFX")

# Before DataFiles/, whose tests sit beside its sources.
if (POSTFX_BUILD_TESTING)
  enable_testing()
endif ()

# The sample-data readers and their file checks (not installed).
if (POSTFX_BUILD_TESTING OR POSTFX_BUILD_EXAMPLES)
  add_subdirectory(DataFiles)
endif ()

if (POSTFX_BUILD_EXAMPLES)
  add_subdirectory(Examples)
endif ()

if (POSTFX_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
