// The OpenGL loader of the VTK being built against: glad from VTK 9.4 on, glew before.
#ifndef vtkPostFXOpenGL_h
#define vtkPostFXOpenGL_h

#include "vtkVersionMacros.h"

#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
#include "vtk_glad.h" // IWYU pragma: export
#else
#include "vtk_glew.h" // IWYU pragma: export
#endif

#endif
