#include "PostFXPlyCheck.h"

#include "PostFXPlyHeader.h"
#include "PostFXReadSupport.h"
#include "PostFXReadText.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

namespace
{
using namespace PostFXDemo;

// One value of the body: its role's rule, or (for a list) its count's.
bool CheckPlyValue(PlyRole role, PlyType type, double real, long long integer,
  std::uint64_t vertices, std::string& why)
{
  if ((role == PlyRole::Finite || role == PlyRole::Texcoords) && !std::isfinite(real))
  {
    why = "a coordinate is not finite";
    return false;
  }
  if (role == PlyRole::Index &&
    (PlyIsReal(type) || integer < 0 || static_cast<std::uint64_t>(integer) >= vertices))
  {
    why = "a face names vertex " + std::to_string(integer) + " of " + std::to_string(vertices);
    return false;
  }
  return true;
}

// A list's count: VTK keeps face lists' counts in a byte.
bool CheckPlyListCount(PlyRole role, long long count, std::string& why)
{
  if (count < 0 || (role != PlyRole::Skipped && count > 255))
  {
    why = "a list declares " + std::to_string(count) + " items (VTK's reader takes 0 to 255)";
    return false;
  }
  return true;
}

bool CheckPlyAsciiBody(std::istream& in, const PlyHeader& header, size_t rowsEnd,
  std::uint64_t vertices, std::string& why)
{
  std::string line;
  for (size_t e = 0; e < rowsEnd; ++e)
  {
    const PlyElement& element = header.Elements[e];
    for (std::uint64_t row = 0; row < element.Count; ++row)
    {
      const std::string where = " (" + element.Name + " " + std::to_string(row) + ")";
      // vtkPLY drops a last line without a line end, and reads one row a line.
      if (!std::getline(in, line) || in.eof())
      {
        why = "the file ends after " + std::to_string(row) + " of " +
          std::to_string(element.Count) + " " + element.Name + " rows";
        return false;
      }
      if (line.size() > PlyLineLimit)
      {
        why = "a line is longer than VTK's reader takes" + where;
        return false;
      }
      const std::vector<std::string> words = SplitWords(line);
      size_t word = 0;
      auto next = [&](PlyType type, double& real, long long& integer) {
        if (word >= words.size())
        {
          why = "a row has too few values" + where;
          return false;
        }
        const std::string& text = words[word++];
        const bool ok = PlyIsReal(type) ? ParseReal(text, real) : ParseInteger(text, integer);
        if (!ok)
        {
          why = "'" + text.substr(0, 20) + "' is not a " +
            (PlyIsReal(type) ? "number" : "integer") + where;
        }
        real = PlyIsReal(type) ? real : static_cast<double>(integer);
        return ok;
      };
      for (const PlyProperty& property : element.Properties)
      {
        const PlyRole role = RoleOf(element.Name, property);
        double real = 0.0;
        long long integer = 0;
        long long items = 1;
        if (property.IsList)
        {
          if (!next(property.CountType, real, items) || !CheckPlyListCount(role, items, why))
          {
            return false;
          }
        }
        for (long long k = 0; k < items; ++k)
        {
          if (!next(property.ValueType, real, integer) ||
            !CheckPlyValue(role, property.ValueType, real, integer, vertices, why))
          {
            why += why.find(" (") == std::string::npos ? where : "";
            return false;
          }
        }
      }
    }
  }
  return true;
}

// A binary value, converted as vtkPLY does (to int and double).
void DecodePlyValue(
  const unsigned char* bytes, PlyType type, bool bigEndian, double& real, long long& integer)
{
  unsigned char b[8];
  const int size = PlyTypeSize(type);
  for (int i = 0; i < size; ++i)
  {
    b[i] = bytes[bigEndian ? size - 1 - i : i]; // little endian in b
  }
  std::uint64_t bits = 0;
  for (int i = size - 1; i >= 0; --i)
  {
    bits = (bits << 8) | b[i];
  }
  if (type == PlyType::Float32)
  {
    const std::uint32_t word = static_cast<std::uint32_t>(bits);
    float value;
    std::memcpy(&value, &word, 4);
    real = value;
    integer = 0;
    return;
  }
  if (type == PlyType::Float64)
  {
    std::memcpy(&real, &bits, 8);
    integer = 0;
    return;
  }
  const bool isSigned = type == PlyType::Int8 || type == PlyType::Int16 || type == PlyType::Int32;
  const int width = 8 * size;
  integer = static_cast<long long>(bits);
  if (isSigned && width > 0 && ((bits >> (width - 1)) & 1u))
  {
    integer -= 1LL << width; // two's complement of a width-bit value
  }
  real = static_cast<double>(integer);
}

bool CheckPlyBinaryBody(std::istream& in, const PlyHeader& header, size_t rowsEnd,
  std::uint64_t vertices, std::string& why)
{
  const bool bigEndian = header.Format == PlyHeader::BinaryBigEndian;
  unsigned char bytes[8];
  std::vector<unsigned char> list;
  for (size_t e = 0; e < rowsEnd; ++e)
  {
    const PlyElement& element = header.Elements[e];
    for (std::uint64_t row = 0; row < element.Count; ++row)
    {
      const std::string where = " (" + element.Name + " " + std::to_string(row) + " of " +
        std::to_string(element.Count) + ")";
      for (const PlyProperty& property : element.Properties)
      {
        const PlyRole role = RoleOf(element.Name, property);
        double real = 0.0;
        long long integer = 0, items = 1;
        if (property.IsList)
        {
          if (!in.read(reinterpret_cast<char*>(bytes), PlyTypeSize(property.CountType)))
          {
            why = "the file ends inside its body" + where;
            return false;
          }
          DecodePlyValue(bytes, property.CountType, bigEndian, real, items);
          if (!CheckPlyListCount(role, items, why))
          {
            why += where;
            return false;
          }
        }
        const size_t size = static_cast<size_t>(PlyTypeSize(property.ValueType));
        if (role == PlyRole::Skipped && property.IsList)
        {
          in.seekg(
            static_cast<std::streamoff>(items) * static_cast<std::streamoff>(size), std::ios::cur);
          continue;
        }
        list.resize(static_cast<size_t>(items) * size);
        if (!in.read(
              reinterpret_cast<char*>(list.data()), static_cast<std::streamsize>(list.size())))
        {
          why = "the file ends inside its body" + where;
          return false;
        }
        for (long long k = 0; k < items; ++k)
        {
          DecodePlyValue(list.data() + k * size, property.ValueType, bigEndian, real, integer);
          if (!CheckPlyValue(role, property.ValueType, real, integer, vertices, why))
          {
            why += where;
            return false;
          }
        }
      }
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
bool PostFXDemo::CheckPlyFile(const std::string& path, std::string& problem)
{
  std::ifstream in(path, std::ios::binary);
  PlyHeader header;
  size_t rowsEnd = 0;
  std::string why;
  if (!ParsePlyHeader(in, header, why) || !CheckPlyLayout(header, rowsEnd, why))
  {
    problem = PostFXDemo::CannotRead(path, "bad PLY header: " + why);
    return false;
  }
  const std::uint64_t bodyStart = static_cast<std::uint64_t>(in.tellg());
  const std::uint64_t size = PostFXDemo::FileSize(path);
  const std::uint64_t body = size > bodyStart ? size - bodyStart : 0;
  std::uint64_t vertices = 0;
  for (const PlyElement& element : header.Elements)
  {
    vertices = element.Name == "vertex" ? element.Count : vertices;
  }
  const bool ok = CheckPlyDeclaredSize(header, rowsEnd, body, why) &&
    (header.Format == PlyHeader::Ascii ? CheckPlyAsciiBody(in, header, rowsEnd, vertices, why)
                                       : CheckPlyBinaryBody(in, header, rowsEnd, vertices, why));
  if (!ok)
  {
    problem = PostFXDemo::CannotRead(path, "bad PLY data: " + why);
    return false;
  }
  // Skipped lists seek; a seek past the end shows only in the position.
  if (header.Format != PlyHeader::Ascii && static_cast<std::uint64_t>(in.tellg()) > size)
  {
    problem = PostFXDemo::CannotRead(path, "bad PLY data: the file ends inside its body");
    return false;
  }
  return true;
}
