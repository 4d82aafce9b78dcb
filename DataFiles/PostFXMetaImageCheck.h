/**
 * The MetaImage (.mha, .mhd) check before vtkMetaImageReader reads a file:
 * the header's keys, the data file (or LOCAL data) holding DimSize x
 * channels x ElementType bytes, and memory. False, with `problem` set, when
 * VTK's reader must not see it.
 */
#ifndef PostFXMetaImageCheck_h
#define PostFXMetaImageCheck_h

#include <string>

namespace PostFXDemo
{
bool CheckMetaImageFile(const std::string& path, std::string& problem);
}

#endif
