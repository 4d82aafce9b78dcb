/**
 * The OBJ check before vtkOBJReader reads a file (faces, lines and points
 * name existing vertices, texture coordinates and normals). False, with
 * `problem` set, when VTK's reader must not see it.
 */
#ifndef PostFXObjCheck_h
#define PostFXObjCheck_h

#include <string>

namespace PostFXDemo
{
bool CheckObjFile(const std::string& path, std::string& problem);
}

#endif
