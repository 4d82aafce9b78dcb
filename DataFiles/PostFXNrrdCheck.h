/**
 * The NRRD (.nrrd, .nhdr) check before vtkNrrdReader reads a file: the
 * fields it reads, the data file pattern, and every data file (or the
 * attached data) holding the declared bytes. False, with `problem` set, when
 * VTK's reader must not see it.
 */
#ifndef PostFXNrrdCheck_h
#define PostFXNrrdCheck_h

#include <string>

namespace PostFXDemo
{
bool CheckNrrdFile(const std::string& path, std::string& problem);
}

#endif
