#include "PostFXDataFileCheck.h"

#include "PostFXReadSupport.h"

//------------------------------------------------------------------------------
std::string PostFXDemo::Folder(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

//------------------------------------------------------------------------------
std::string PostFXDemo::BesideHeader(const std::string& header, const std::string& name)
{
  return !name.empty() && name[0] == '/' ? name : Folder(header) + "/" + name;
}

//------------------------------------------------------------------------------
bool PostFXDemo::CheckDataFile(
  const std::string& header, const std::string& data, std::string& problem)
{
  std::string why;
  if (!PostFXDemo::CheckInputFile(data, why))
  {
    problem = PostFXDemo::CannotRead(header, "its data file: " + why);
    return false;
  }
  return true;
}

// `available` bytes must hold `values` values of `size` bytes (raw) or their
// text (at least two characters a value but the last).
//------------------------------------------------------------------------------
bool PostFXDemo::CheckDataBytes(const std::string& header, const std::string& data,
  std::uint64_t values, int size, bool text, std::uint64_t available, std::string& problem)
{
  const std::uint64_t needed = text
    ? (values ? PostFXDemo::SaturatingProduct({ values, 2 }) - 1 : 0)
    : PostFXDemo::SaturatingProduct({ values, static_cast<std::uint64_t>(size) });
  if (needed > available)
  {
    problem = PostFXDemo::CannotRead(header,
      "it declares " + std::to_string(values) + " values (" + PostFXDemo::ByteCount(needed) +
        ") but '" + data + "' holds " + PostFXDemo::ByteCount(available) + " of data");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool PostFXDemo::CheckMemory(const std::string& header, std::uint64_t bytes, std::string& problem)
{
  if (bytes > PostFXDemo::MemoryLimit())
  {
    problem = PostFXDemo::CannotRead(header,
      "it declares " + PostFXDemo::ByteCount(bytes) + " of voxels, more than this machine's " +
        PostFXDemo::ByteCount(PostFXDemo::MemoryLimit()) + " of memory");
    return false;
  }
  return true;
}
