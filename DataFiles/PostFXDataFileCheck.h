/**
 * Checks of the data files a volume header names (MetaImage, NRRD): that
 * they exist and hold the bytes the header declares, and that the voxels fit
 * in memory.
 */
#ifndef PostFXDataFileCheck_h
#define PostFXDataFileCheck_h

#include <cstddef>
#include <cstdint>
#include <string>

namespace PostFXDemo
{
/** The folder of `path` ("." when none). */
std::string Folder(const std::string& path);

/** A data file named in a header: relative to the header's folder. */
std::string BesideHeader(const std::string& header, const std::string& name);

// A data file a header names must exist and be readable: the problem names
// both files (MetaIO and vtkNrrdReader only say they cannot open "a" file).
bool CheckDataFile(const std::string& header, const std::string& data, std::string& problem);

// `available` bytes must hold `values` values of `size` bytes (raw) or their
// text (at least two characters a value but the last).
bool CheckDataBytes(const std::string& header, const std::string& data, std::uint64_t values,
  int size, bool text, std::uint64_t available, std::string& problem);

/** A voxel type's name in a header, and its size in bytes. */
struct TypeName
{
  const char* Name;
  int Size;
};

/** The size of the type named `type` in `types`; 0 when none has that name. */
template <size_t N>
int TypeSize(const std::string& type, const TypeName (&types)[N])
{
  for (const TypeName& entry : types)
  {
    if (type == entry.Name)
    {
      return entry.Size;
    }
  }
  return 0;
}

/** `bytes` of voxels must fit in this machine's memory. */
bool CheckMemory(const std::string& header, std::uint64_t bytes, std::string& problem);
}

#endif
