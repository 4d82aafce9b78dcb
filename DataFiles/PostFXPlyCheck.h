/**
 * The PLY check before vtkPLYReader reads a file: the header (PostFXPlyHeader)
 * and every value of the body VTK stores. False, with `problem` set, when
 * VTK's reader must not see the file.
 */
#ifndef PostFXPlyCheck_h
#define PostFXPlyCheck_h

#include <string>

namespace PostFXDemo
{
bool CheckPlyFile(const std::string& path, std::string& problem);
}

#endif
