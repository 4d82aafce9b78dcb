#include "PostFXStlCheck.h"

#include "PostFXReadSupport.h"
#include "PostFXReadText.h"

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

namespace
{
using namespace PostFXDemo;

// STL. vtkSTLReader sizes a binary file's arrays from its triangle count (it
// can be 4 billion) and reads to the end of the file whatever the count says;
// it merges points with a locator whose buckets NaN or Inf coordinates index
// outside. Checked: a binary file is exactly 84 + 50 bytes a triangle, and
// every vertex coordinate (binary or ASCII) is finite. The ASCII grammar VTK
// checks itself (a truncated file fails its state machine).
bool CheckBinaryStl(const std::string& path, std::string& problem)
{
  const std::uint64_t size = PostFXDemo::FileSize(path);
  std::ifstream in(path, std::ios::binary);
  unsigned char head[84];
  if (size < 84 || !in.read(reinterpret_cast<char*>(head), 84))
  {
    problem = PostFXDemo::CannotRead(path,
      "a binary STL file of " + PostFXDemo::ByteCount(size) +
        " is shorter than its 84-byte header");
    return false;
  }
  const std::uint64_t triangles = static_cast<std::uint64_t>(head[80]) |
    (static_cast<std::uint64_t>(head[81]) << 8) | (static_cast<std::uint64_t>(head[82]) << 16) |
    (static_cast<std::uint64_t>(head[83]) << 24);
  if (triangles == 0 || size != 84 + 50 * triangles)
  {
    problem = PostFXDemo::CannotRead(path,
      "binary STL header declares " + std::to_string(triangles) + " triangles (" +
        PostFXDemo::ByteCount(84 + 50 * triangles) + ") but the file holds " +
        PostFXDemo::ByteCount(size));
    return false;
  }
  unsigned char facet[50];
  for (std::uint64_t t = 0; t < triangles; ++t)
  {
    in.read(reinterpret_cast<char*>(facet), 50);
    for (int c = 3; c < 12; ++c) // the normal (0..2) is not kept
    {
      const unsigned char* b = facet + 4 * c;
      const std::uint32_t bits = static_cast<std::uint32_t>(b[0]) |
        (static_cast<std::uint32_t>(b[1]) << 8) | (static_cast<std::uint32_t>(b[2]) << 16) |
        (static_cast<std::uint32_t>(b[3]) << 24);
      float value;
      std::memcpy(&value, &bits, 4);
      if (!std::isfinite(value))
      {
        problem = PostFXDemo::CannotRead(
          path, "triangle " + std::to_string(t) + " has a coordinate that is not finite");
        return false;
      }
    }
  }
  return true;
}

bool CheckAsciiStl(const std::string& path, std::string& problem)
{
  std::ifstream in(path);
  std::string line;
  for (std::uint64_t number = 1; std::getline(in, line); ++number)
  {
    const std::vector<std::string> words = SplitWords(line);
    if (words.empty() || Lower(words[0]) != "vertex")
    {
      continue;
    }
    double xyz[3];
    for (int i = 0; i < 3; ++i)
    {
      if (words.size() < 4 || !ParseReal(words[1 + i], xyz[i]) || !std::isfinite(xyz[i]))
      {
        problem = PostFXDemo::CannotRead(
          path, "line " + std::to_string(number) + ": a vertex needs three finite coordinates");
        return false;
      }
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool PostFXDemo::CheckStlFile(const std::string& path, std::string& problem)
{
  // The same test vtkSTLReader uses to tell ASCII from binary.
  return vtksys::SystemTools::DetectFileType(path.c_str()) == vtksys::SystemTools::FileTypeText
    ? CheckAsciiStl(path, problem)
    : CheckBinaryStl(path, problem);
}
