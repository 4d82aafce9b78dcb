/**
 * The one mesh reader of the examples, benchmarks and tests: .ply, .vtp,
 * .stl, .obj and legacy .vtk (any dataset; its surface is extracted).
 *
 * A damaged file gives an error, not a crash: each file is checked before
 * the VTK reader that would crash, hang or allocate without bound on it
 * (PLY structure and face indices, binary STL size, OBJ indices, legacy
 * sections, XML declared sizes), VTK's messages are captured during the read
 * (one line reaches the user), and the data read is checked (cell point ids in
 * range, finite coordinates, a surface to show). See docs/user-guide.md.
 */
#ifndef PostFXMeshReader_h
#define PostFXMeshReader_h

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace PostFXDemo
{
/**
 * Read the mesh at `path` by its extension. nullptr and `problem` (one line
 * naming the file) when it cannot be read, is damaged or holds no surface.
 */
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path, std::string& problem);
}

#endif
