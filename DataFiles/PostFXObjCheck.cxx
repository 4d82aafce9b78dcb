#include "PostFXObjCheck.h"

#include "PostFXReadSupport.h"
#include "PostFXReadText.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <vector>

namespace
{
using namespace PostFXDemo;

// OBJ. vtkOBJReader looks texture coordinates up by index while it reads
// (an index out of range reads outside its list) and copies points, normals
// and texture coordinates by index when it splits vertices. Checked: every
// corner of every f, l and p line is "v", "v/t", "v/t/n" or "v//n", each index
// naming an existing v, vt or vn (a negative one counting back from the
// current line, as VTK does). OBJ declares no sizes: a file cut at a line end
// is a valid, smaller mesh.

// vtkOBJReader reads "v x y z" with a stream and keeps the previous values of
// what does not parse ("nan", "inf", a missing or out-of-range number).
bool CheckObjVertex(const std::vector<std::string>& words)
{
  if (words.size() < 4)
  {
    return false;
  }
  for (int i = 1; i <= 3; ++i)
  {
    double value = 0.0;
    if (!ParseReal(words[i], value) || !(std::fabs(value) <= std::numeric_limits<float>::max()))
    {
      return false;
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool PostFXDemo::CheckObjFile(const std::string& path, std::string& problem)
{
  struct Kind
  {
    const char* Name;
    std::uint64_t SoFar = 0;
    long long MaxPositive = 0;
    std::uint64_t MaxLine = 0;
  } kinds[3] = { { "vertex" }, { "texture coordinate" }, { "normal" } };

  std::ifstream in(path);
  std::string line, more;
  for (std::uint64_t number = 1; std::getline(in, line); ++number)
  {
    const std::vector<std::string> first = SplitWords(line);
    if (first.empty())
    {
      continue;
    }
    const std::string& command = first[0];
    if (command == "v" && !CheckObjVertex(first))
    {
      problem = PostFXDemo::CannotRead(
        path, "line " + std::to_string(number) + ": a vertex needs three finite coordinates");
      return false;
    }
    if (command == "v" || command == "vt" || command == "vn")
    {
      ++kinds[command == "v" ? 0 : command == "vt" ? 1 : 2].SoFar;
      continue;
    }
    if (command != "f" && command != "l" && command != "p")
    {
      continue;
    }
    // A backslash at the end of the line continues it (VTK reads on too).
    while (!line.empty() && line.find_last_not_of(" \t\r") != std::string::npos &&
      line[line.find_last_not_of(" \t\r")] == '\\' && std::getline(in, more))
    {
      line = line.substr(0, line.find_last_not_of(" \t\r")) + " " + more;
      ++number;
    }
    const std::vector<std::string> words = SplitWords(line);
    for (size_t w = 1; w < words.size(); ++w)
    {
      const std::string& corner = words[w];
      if (corner == "\\")
      {
        continue;
      }
      // "v", "v/t", "v/t/n" or "v//n": up to three slash-separated indices.
      std::vector<std::string> parts(1);
      for (char c : corner)
      {
        if (c == '/')
          parts.emplace_back();
        else
          parts.back() += c;
      }
      bool ok = parts.size() <= 3 && !parts[0].empty() && !(parts.size() == 2 && parts[1].empty());
      for (size_t p = 0; ok && p < parts.size(); ++p)
      {
        long long index = 0;
        if (parts[p].empty())
        {
          continue; // the "v//n" form
        }
        Kind& kind = kinds[p];
        ok = ParseInteger(parts[p], index) && index != 0 &&
          index >= std::numeric_limits<int>::min() && index <= std::numeric_limits<int>::max();
        if (ok && index < 0 && static_cast<std::uint64_t>(-index) > kind.SoFar)
        {
          problem = PostFXDemo::CannotRead(path,
            "line " + std::to_string(number) + " names " + kind.Name + " " + std::to_string(index) +
              " with only " + std::to_string(kind.SoFar) + " before it");
          return false;
        }
        if (ok && index > kind.MaxPositive)
        {
          kind.MaxPositive = index;
          kind.MaxLine = number;
        }
      }
      if (!ok)
      {
        problem = PostFXDemo::CannotRead(path,
          "line " + std::to_string(number) + ": '" + corner.substr(0, 30) +
            "' is not a corner (v, v/t, v/t/n or v//n indices)");
        return false;
      }
    }
  }
  for (const Kind& kind : kinds)
  {
    if (static_cast<std::uint64_t>(kind.MaxPositive) > kind.SoFar)
    {
      problem = PostFXDemo::CannotRead(path,
        "line " + std::to_string(kind.MaxLine) + " names " + kind.Name + " " +
          std::to_string(kind.MaxPositive) + " of " + std::to_string(kind.SoFar));
      return false;
    }
  }
  return true;
}
