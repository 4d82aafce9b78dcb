/**
 * The STL check before vtkSTLReader reads a file (binary size and finite
 * coordinates). False, with `problem` set, when VTK's reader must not see it.
 */
#ifndef PostFXStlCheck_h
#define PostFXStlCheck_h

#include <string>

namespace PostFXDemo
{
bool CheckStlFile(const std::string& path, std::string& problem);
}

#endif
