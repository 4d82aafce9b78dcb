/**
 * The check of a mesh VTK's readers have read, before filters and mappers
 * see it: finite points, cell point ids in range, attribute arrays of the
 * right length. False, with `problem` set, when the data must not be used.
 */
#ifndef PostFXMeshCheck_h
#define PostFXMeshCheck_h

#include <string>

class vtkDataSet;

namespace PostFXDemo
{
bool CheckMeshData(vtkDataSet* data, const std::string& path, std::string& problem);
}

#endif
