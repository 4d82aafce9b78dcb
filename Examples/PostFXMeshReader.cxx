#include "PostFXMeshReader.h"

#include "PostFXLegacyFile.h"
#include "PostFXReadSupport.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSTLReader.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

namespace
{
std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string Extension(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  return Lower(path.substr(dot + 1));
}

// Words separated by spaces, tabs or carriage returns (as vtkPLY splits lines).
std::vector<std::string> SplitWords(const std::string& line)
{
  std::vector<std::string> words;
  size_t at = 0;
  while (true)
  {
    at = line.find_first_not_of(" \t\r", at);
    if (at == std::string::npos)
    {
      return words;
    }
    const size_t end = line.find_first_of(" \t\r", at);
    words.push_back(line.substr(at, end - at));
    at = end;
  }
}

bool ParseInteger(const std::string& word, long long& value)
{
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(word.c_str(), &end, 10);
  return end != word.c_str() && *end == '\0' && errno == 0;
}

bool ParseReal(const std::string& word, double& value)
{
  char* end = nullptr;
  value = std::strtod(word.c_str(), &end);
  return end != word.c_str() && *end == '\0';
}

//==============================================================================
// PLY. VTK 9.1's vtkPLYReader trusts the file: a truncated body or a short
// line leaves a face's index list unset and it frees a garbage pointer
// ("free(): invalid size"); it indexes an ASCII line's words past their end;
// face indices are not checked; a missing end_header, a missing x/y/z or a face
// element before the vertices use freed or null memory; counts go through
// atoi. So the header, the layout and every value VTK stores are checked here.
enum class PlyType
{
  Invalid,
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

PlyType PlyTypeFromName(const std::string& name)
{
  static const struct
  {
    const char* Name;
    PlyType Type;
  } names[] = { { "char", PlyType::Int8 }, { "int8", PlyType::Int8 }, { "uchar", PlyType::UInt8 },
    { "uint8", PlyType::UInt8 }, { "short", PlyType::Int16 }, { "int16", PlyType::Int16 },
    { "ushort", PlyType::UInt16 }, { "uint16", PlyType::UInt16 }, { "int", PlyType::Int32 },
    { "int32", PlyType::Int32 }, { "uint", PlyType::UInt32 }, { "uint32", PlyType::UInt32 },
    { "float", PlyType::Float32 }, { "float32", PlyType::Float32 }, { "double", PlyType::Float64 },
    { "float64", PlyType::Float64 } };
  for (const auto& entry : names)
  {
    if (name == entry.Name)
    {
      return entry.Type;
    }
  }
  return PlyType::Invalid;
}

int PlyTypeSize(PlyType type)
{
  switch (type)
  {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
    default:
      return 0;
  }
}

bool PlyIsReal(PlyType type)
{
  return type == PlyType::Float32 || type == PlyType::Float64;
}

struct PlyProperty
{
  std::string Name;
  bool IsList = false;
  PlyType CountType = PlyType::Invalid;
  PlyType ValueType = PlyType::Invalid;
};

struct PlyElement
{
  std::string Name;
  std::uint64_t Count = 0;
  std::vector<PlyProperty> Properties;
};

struct PlyHeader
{
  enum
  {
    Ascii,
    BinaryLittleEndian,
    BinaryBigEndian
  } Format = Ascii;
  std::vector<PlyElement> Elements;
};

// vtkPLY reads lines into 4096-byte buffers: a longer line fails to read.
const size_t PlyLineLimit = 4094;

// The header, line by line, strictly: "ply", a known format, elements with
// counts and typed properties, and end_header (VTK reads on without it).
bool ParsePlyHeader(std::istream& in, PlyHeader& header, std::string& why)
{
  std::string line;
  if (!std::getline(in, line) || SplitWords(line) != std::vector<std::string>{ "ply" })
  {
    why = "it does not start with a 'ply' line";
    return false;
  }
  bool format = false;
  while (std::getline(in, line))
  {
    if (line.size() > PlyLineLimit)
    {
      why = "a header line is longer than VTK's reader takes";
      return false;
    }
    // vtkPLY renames every "vertex_index" to "vertex_indices".
    const size_t index = line.find("vertex_index");
    if (index != std::string::npos && line.compare(index, 14, "vertex_indices") != 0)
    {
      line.replace(index, 12, "vertex_indices");
    }
    const std::vector<std::string> words = SplitWords(line);
    if (words.empty())
    {
      why = "a blank line inside its header (VTK's reader stops there)";
      return false;
    }
    const std::string& keyword = words[0];
    if (keyword == "comment" || keyword == "obj_info")
    {
      continue;
    }
    if (keyword == "end_header")
    {
      if (!format || header.Elements.empty())
      {
        why = "its header has no format line or no elements";
        return false;
      }
      return true;
    }
    if (keyword == "format")
    {
      if (words.size() != 3 || format)
      {
        why = "a bad format line";
        return false;
      }
      if (words[1] == "ascii")
        header.Format = PlyHeader::Ascii;
      else if (words[1] == "binary_little_endian")
        header.Format = PlyHeader::BinaryLittleEndian;
      else if (words[1] == "binary_big_endian")
        header.Format = PlyHeader::BinaryBigEndian;
      else
      {
        why = "unknown format '" + words[1].substr(0, 30) + "'";
        return false;
      }
      format = true;
    }
    else if (keyword == "element")
    {
      long long count = 0;
      if (words.size() != 3 || !ParseInteger(words[2], count) || count < 0)
      {
        why = "a bad element line '" + line.substr(0, 60) + "'";
        return false;
      }
      if (count > std::numeric_limits<int>::max()) // VTK counts elements in an int
      {
        why = "element " + words[1] + " declares " + words[2] +
          " items, more than VTK's reader can count";
        return false;
      }
      header.Elements.push_back(PlyElement{ words[1], static_cast<std::uint64_t>(count), {} });
    }
    else if (keyword == "property")
    {
      if (header.Elements.empty())
      {
        why = "a property before any element";
        return false;
      }
      PlyProperty property;
      if (words.size() == 5 && words[1] == "list")
      {
        property.IsList = true;
        property.CountType = PlyTypeFromName(words[2]);
        property.ValueType = PlyTypeFromName(words[3]);
        property.Name = words[4];
        if (property.CountType == PlyType::Invalid || PlyIsReal(property.CountType))
        {
          why = "list '" + property.Name + "' has no integer count type";
          return false;
        }
      }
      else if (words.size() == 3 && words[1] != "list")
      {
        property.ValueType = PlyTypeFromName(words[1]);
        property.Name = words[2];
      }
      else
      {
        why = "a bad property line '" + line.substr(0, 60) + "'";
        return false;
      }
      if (property.ValueType == PlyType::Invalid)
      {
        why = "property '" + property.Name + "' has an unknown type";
        return false;
      }
      header.Elements.back().Properties.push_back(property);
    }
    else
    {
      why = "an unknown header line '" + line.substr(0, 60) + "'";
      return false;
    }
  }
  why = "the file ends before end_header";
  return false;
}

// What vtkPLYReader stores of a property, which the body check looks at.
enum class PlyRole
{
  Skipped,  // read and dropped (or a color byte: any value is fine)
  Finite,   // a coordinate, normal or texture coordinate: NaN or Inf refused
  Index,    // a face's vertex index: [0, vertices)
  Texcoords // a face's texture coordinates: a list of finite values
};

PlyRole RoleOf(const std::string& element, const PlyProperty& property)
{
  static const char* const finiteVertex[] = { "x", "y", "z", "u", "v", "texture_u", "texture_v",
    "nx", "ny", "nz" };
  if (element == "vertex" &&
    std::find(std::begin(finiteVertex), std::end(finiteVertex), property.Name) !=
      std::end(finiteVertex))
  {
    return PlyRole::Finite;
  }
  if (element == "face" && property.Name == "vertex_indices")
  {
    return PlyRole::Index;
  }
  if (element == "face" && property.Name == "texcoord")
  {
    return PlyRole::Texcoords;
  }
  return PlyRole::Skipped;
}

const PlyProperty* FindProperty(const PlyElement& element, const char* name)
{
  for (const PlyProperty& property : element.Properties)
  {
    if (property.Name == name)
    {
      return &property;
    }
  }
  return nullptr;
}

// The layout vtkPLYReader can read: vertices with scalar x, y, z, then
// (optionally) faces with a list of integer vertex_indices. It reads only the
// rows of "vertex" and "face", in file order, so no other element may come
// before them. `rowsEnd` is the number of elements whose rows VTK reads.
bool CheckPlyLayout(const PlyHeader& header, size_t& rowsEnd, std::string& why)
{
  int vertexAt = -1, faceAt = -1;
  for (size_t i = 0; i < header.Elements.size(); ++i)
  {
    const std::string& name = header.Elements[i].Name;
    int* at = name == "vertex" ? &vertexAt : name == "face" ? &faceAt : nullptr;
    if (at && *at >= 0)
    {
      why = "two '" + name + "' elements";
      return false;
    }
    if (at)
    {
      *at = static_cast<int>(i);
    }
  }
  if (vertexAt < 0)
  {
    why = "it has no vertex element";
    return false;
  }
  if (faceAt >= 0 && faceAt < vertexAt)
  {
    why = "its faces come before its vertices (VTK's reader needs the vertices first)";
    return false;
  }
  rowsEnd = static_cast<size_t>(std::max(vertexAt, faceAt)) + 1;
  for (size_t i = 0; i < rowsEnd; ++i)
  {
    const PlyElement& element = header.Elements[i];
    if (element.Name != "vertex" && element.Name != "face")
    {
      why = "element '" + element.Name +
        "' comes before the vertices or faces (VTK's reader does not skip it)";
      return false;
    }
    for (const PlyProperty& property : element.Properties)
    {
      const PlyRole role = RoleOf(element.Name, property);
      const bool wantsList = role == PlyRole::Index || role == PlyRole::Texcoords;
      // Colors and intensity are stored as bytes from scalars.
      const bool stored = role != PlyRole::Skipped || property.Name == "red" ||
        property.Name == "green" || property.Name == "blue" || property.Name == "alpha" ||
        property.Name == "intensity" || property.Name.rfind("diffuse_", 0) == 0;
      if (stored && property.IsList != wantsList)
      {
        why = element.Name + " property '" + property.Name + "' must be " +
          (wantsList ? "a list" : "a single value");
        return false;
      }
      if (role == PlyRole::Index && PlyIsReal(property.ValueType))
      {
        why = "face vertex_indices must be integers";
        return false;
      }
    }
  }
  const PlyElement& vertex = header.Elements[vertexAt];
  for (const char* axis : { "x", "y", "z" })
  {
    if (!FindProperty(vertex, axis))
    {
      why = std::string("its vertices have no '") + axis + "' property";
      return false;
    }
  }
  if (faceAt >= 0 && !FindProperty(header.Elements[faceAt], "vertex_indices"))
  {
    why = "its faces have no vertex_indices list";
    return false;
  }
  return true;
}

// Lower bounds on the body: a binary row takes at least its scalars and list
// counts; an ASCII row at least two characters a value.
bool CheckPlyDeclaredSize(
  const PlyHeader& header, size_t rowsEnd, std::uint64_t bodyBytes, std::string& why)
{
  std::uint64_t needed = 0, memory = 0;
  for (size_t i = 0; i < rowsEnd; ++i)
  {
    const PlyElement& element = header.Elements[i];
    std::uint64_t row = 0;
    for (const PlyProperty& property : element.Properties)
    {
      row += header.Format == PlyHeader::Ascii
        ? 2
        : static_cast<std::uint64_t>(
            PlyTypeSize(property.IsList ? property.CountType : property.ValueType));
    }
    const std::uint64_t bytes = PostFXDemo::SaturatingProduct({ element.Count, row });
    if (__builtin_add_overflow(needed, bytes, &needed))
    {
      needed = std::numeric_limits<std::uint64_t>::max();
    }
    // VTK keeps 3 floats a vertex, an offset and 3 ids a face (and more).
    const std::uint64_t kept =
      PostFXDemo::SaturatingProduct({ element.Count, element.Name == "vertex" ? 12u : 32u });
    if (__builtin_add_overflow(memory, kept, &memory))
    {
      memory = std::numeric_limits<std::uint64_t>::max();
    }
  }
  if (needed > bodyBytes)
  {
    why = "its header declares at least " + PostFXDemo::ByteCount(needed) +
      " of vertices and faces but " + PostFXDemo::ByteCount(bodyBytes) + " follow it";
    return false;
  }
  if (memory > PostFXDemo::MemoryLimit())
  {
    why = "its header declares more data than this machine's memory holds";
    return false;
  }
  return true;
}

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
      auto next = [&](PlyType type, double& real, long long& integer)
      {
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
  switch (type)
  {
    case PlyType::Int8:
      integer = static_cast<std::int8_t>(bits);
      break;
    case PlyType::UInt8:
      integer = static_cast<std::uint8_t>(bits);
      break;
    case PlyType::Int16:
      integer = static_cast<std::int16_t>(bits);
      break;
    case PlyType::UInt16:
      integer = static_cast<std::uint16_t>(bits);
      break;
    case PlyType::Int32:
      integer = static_cast<std::int32_t>(bits);
      break;
    case PlyType::UInt32:
      integer = static_cast<std::uint32_t>(bits);
      break;
    case PlyType::Float32:
    {
      const std::uint32_t word = static_cast<std::uint32_t>(bits);
      float value;
      std::memcpy(&value, &word, 4);
      real = value;
      integer = 0;
      return;
    }
    case PlyType::Float64:
    {
      double value;
      std::memcpy(&value, &bits, 8);
      real = value;
      integer = 0;
      return;
    }
    default:
      integer = 0;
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

bool CheckPlyFile(const std::string& path, std::string& problem)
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

//==============================================================================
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

bool CheckStlFile(const std::string& path, std::string& problem)
{
  // The same test vtkSTLReader uses to tell ASCII from binary.
  return vtksys::SystemTools::DetectFileType(path.c_str()) == vtksys::SystemTools::FileTypeText
    ? CheckAsciiStl(path, problem)
    : CheckBinaryStl(path, problem);
}

//==============================================================================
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

bool CheckObjFile(const std::string& path, std::string& problem)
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

//==============================================================================
// The data read. VTK's readers do not check point ids (XML, legacy 5.x cell
// arrays are taken as stored), nor NaN coordinates: the surface filter and
// the mappers would read outside their arrays or draw nothing sensible.
bool CheckFinitePoints(vtkPoints* points, std::string& why)
{
  vtkDataArray* data = points ? points->GetData() : nullptr;
  if (!data || data->GetNumberOfTuples() == 0)
  {
    why = "it holds no points";
    return false;
  }
  const vtkIdType count = data->GetNumberOfTuples();
  const int components = data->GetNumberOfComponents();
  for (vtkIdType i = 0; i < count; ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      if (!std::isfinite(data->GetComponent(i, c)))
      {
        why = "point " + std::to_string(i) + " has a coordinate that is not finite";
        return false;
      }
    }
  }
  return true;
}

// Offsets start at 0, never decrease and end at the connectivity's size;
// every id names a point.
bool CheckCellArray(vtkCellArray* cells, vtkIdType points, const char* what, std::string& why)
{
  if (!cells)
  {
    return true;
  }
  vtkDataArray* offsets = cells->GetOffsetsArray();
  vtkDataArray* connectivity = cells->GetConnectivityArray();
  const vtkIdType count = offsets ? offsets->GetNumberOfValues() : 0;
  const vtkIdType size = connectivity ? connectivity->GetNumberOfValues() : 0;
  if (count == 0)
  {
    if (size == 0)
    {
      return true;
    }
    why = std::string("its ") + what + " have ids but no offsets";
    return false;
  }
  double previous = 0.0;
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double offset = offsets->GetComponent(i, 0);
    if ((i == 0 && offset != 0.0) || offset < previous || offset > size ||
      (i == count - 1 && offset != size))
    {
      why = std::string("its ") + what + " offsets are out of order or out of range";
      return false;
    }
    previous = offset;
  }
  for (vtkIdType i = 0; i < size; ++i)
  {
    const double id = connectivity->GetComponent(i, 0);
    if (!(id >= 0.0 && id < points))
    {
      why = std::string("one of its ") + what + " names point " +
        std::to_string(static_cast<long long>(id)) + " of " + std::to_string(points);
      return false;
    }
  }
  return true;
}

// Points a cell of `type` must have: a fixed number, or at least -n; 0 for
// types the surface filter is not given here (polyhedra, higher order).
int CellTypePoints(int type)
{
  switch (type)
  {
    case VTK_EMPTY_CELL:
      return 0;
    case VTK_VERTEX:
      return 1;
    case VTK_POLY_VERTEX:
      return -1;
    case VTK_LINE:
      return 2;
    case VTK_POLY_LINE:
      return -2;
    case VTK_TRIANGLE:
      return 3;
    case VTK_TRIANGLE_STRIP:
    case VTK_POLYGON:
      return -3;
    case VTK_PIXEL:
    case VTK_QUAD:
    case VTK_TETRA:
      return 4;
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
      return 8;
    case VTK_WEDGE:
      return 6;
    case VTK_PYRAMID:
      return 5;
    case VTK_PENTAGONAL_PRISM:
      return 10;
    case VTK_HEXAGONAL_PRISM:
      return 12;
    case VTK_QUADRATIC_EDGE:
      return 3;
    case VTK_QUADRATIC_TRIANGLE:
      return 6;
    case VTK_QUADRATIC_QUAD:
      return 8;
    case VTK_QUADRATIC_TETRA:
      return 10;
    case VTK_QUADRATIC_HEXAHEDRON:
      return 20;
    case VTK_QUADRATIC_WEDGE:
      return 15;
    case VTK_QUADRATIC_PYRAMID:
      return 13;
    case VTK_BIQUADRATIC_QUAD:
      return 9;
    case VTK_TRIQUADRATIC_HEXAHEDRON:
      return 27;
    case VTK_QUADRATIC_LINEAR_QUAD:
      return 6;
    case VTK_QUADRATIC_LINEAR_WEDGE:
      return 12;
    case VTK_BIQUADRATIC_QUADRATIC_WEDGE:
      return 18;
    case VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON:
      return 24;
    case VTK_BIQUADRATIC_TRIANGLE:
      return 7;
    case VTK_CUBIC_LINE:
      return 4;
    default:
      return std::numeric_limits<int>::min();
  }
}

bool CheckUnstructuredCells(vtkUnstructuredGrid* grid, std::string& why)
{
  vtkCellArray* cells = grid->GetCells();
  if (!CheckCellArray(cells, grid->GetNumberOfPoints(), "cells", why))
  {
    return false;
  }
  const vtkIdType count = cells ? cells->GetNumberOfCells() : 0;
  vtkUnsignedCharArray* types = grid->GetCellTypesArray();
  if (count > 0 && (!types || types->GetNumberOfValues() != count))
  {
    why = "it has " + std::to_string(count) + " cells but " +
      std::to_string(types ? types->GetNumberOfValues() : 0) + " cell types";
    return false;
  }
  for (vtkIdType i = 0; i < count; ++i)
  {
    const int type = types->GetValue(i);
    const int expected = CellTypePoints(type);
    const vtkIdType size = cells->GetCellSize(i);
    if (expected == std::numeric_limits<int>::min())
    {
      why = "cell " + std::to_string(i) + " has a type (" + std::to_string(type) +
        ") postfx-view does not draw";
      return false;
    }
    if (expected >= 0 ? size != expected : size < -expected)
    {
      why = "cell " + std::to_string(i) + " of type " + std::to_string(type) + " has " +
        std::to_string(size) + " points";
      return false;
    }
  }
  return true;
}

// Point and cell arrays at least as long as the points and cells (the
// surface filter copies them by id).
bool CheckAttributeSizes(vtkDataSet* data, std::string& why)
{
  const struct
  {
    vtkFieldData* Arrays;
    vtkIdType Needed;
    const char* What;
  } sets[] = { { data->GetPointData(), data->GetNumberOfPoints(), "point" },
    { data->GetCellData(), data->GetNumberOfCells(), "cell" } };
  for (const auto& set : sets)
  {
    for (int i = 0; set.Arrays && i < set.Arrays->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* array = set.Arrays->GetAbstractArray(i);
      if (array && array->GetNumberOfTuples() < set.Needed)
      {
        why = std::string(set.What) + " array '" + (array->GetName() ? array->GetName() : "") +
          "' has " + std::to_string(array->GetNumberOfTuples()) + " values for " +
          std::to_string(set.Needed) + " " + set.What + "s";
        return false;
      }
    }
  }
  return true;
}

bool CheckMeshData(vtkDataSet* data, const std::string& path, std::string& problem)
{
  std::string why;
  bool ok = true;
  if (auto* poly = vtkPolyData::SafeDownCast(data))
  {
    const vtkIdType points = poly->GetNumberOfPoints();
    ok = CheckFinitePoints(poly->GetPoints(), why) &&
      CheckCellArray(poly->GetVerts(), points, "vertices", why) &&
      CheckCellArray(poly->GetLines(), points, "lines", why) &&
      CheckCellArray(poly->GetPolys(), points, "polygons", why) &&
      CheckCellArray(poly->GetStrips(), points, "strips", why);
  }
  else if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data))
  {
    ok = CheckFinitePoints(grid->GetPoints(), why) && CheckUnstructuredCells(grid, why);
  }
  else if (auto* structured = vtkStructuredGrid::SafeDownCast(data))
  {
    int dims[3];
    structured->GetDimensions(dims);
    ok = CheckFinitePoints(structured->GetPoints(), why);
    if (ok && structured->GetNumberOfPoints() != vtkIdType(dims[0]) * dims[1] * dims[2])
    {
      ok = false;
      why = "its point count does not match its dimensions";
    }
  }
  else if (auto* rectilinear = vtkRectilinearGrid::SafeDownCast(data))
  {
    int dims[3];
    rectilinear->GetDimensions(dims);
    vtkDataArray* axes[3] = { rectilinear->GetXCoordinates(), rectilinear->GetYCoordinates(),
      rectilinear->GetZCoordinates() };
    for (int a = 0; ok && a < 3; ++a)
    {
      ok = axes[a] && axes[a]->GetNumberOfTuples() == dims[a];
      for (vtkIdType i = 0; ok && i < dims[a]; ++i)
      {
        ok = std::isfinite(axes[a]->GetComponent(i, 0));
      }
    }
    why = ok ? "" : "its coordinates do not match its dimensions or are not finite";
  }
  else
  {
    ok = false;
    why =
      std::string("it holds a ") + (data ? data->GetClassName() : "data object") + ", not a mesh";
  }
  if (!ok || !CheckAttributeSizes(data, why))
  {
    problem = PostFXDemo::CannotRead(path, why);
    return false;
  }
  return true;
}

//==============================================================================
// One reader per extension, after the file check that protects it.
template <typename Reader>
vtkSmartPointer<vtkDataSet> RunReader(const std::string& path, std::string& problem)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  if (!PostFXDemo::UpdateReader(reader, path, problem))
  {
    return nullptr;
  }
  vtkSmartPointer<vtkDataSet> data = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (!data)
  {
    problem = PostFXDemo::CannotRead(path, "it holds no dataset");
  }
  return data;
}

vtkSmartPointer<vtkDataSet> ReadMeshFile(
  const std::string& path, const std::string& ext, std::string& problem)
{
  if (ext == "ply")
  {
    return CheckPlyFile(path, problem) ? RunReader<vtkPLYReader>(path, problem) : nullptr;
  }
  if (ext == "vtp")
  {
    return PostFXDemo::CheckXMLDeclaredSize(path, problem)
      ? RunReader<vtkXMLPolyDataReader>(path, problem)
      : nullptr;
  }
  if (ext == "stl")
  {
    return CheckStlFile(path, problem) ? RunReader<vtkSTLReader>(path, problem) : nullptr;
  }
  if (ext == "obj")
  {
    return CheckObjFile(path, problem) ? RunReader<vtkOBJReader>(path, problem) : nullptr;
  }
  return PostFXDemo::CheckLegacyFile(path, problem)
    ? RunReader<vtkGenericDataObjectReader>(path, problem)
    : nullptr;
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> PostFXDemo::ReadMesh(const std::string& path, std::string& problem)
{
  if (!CheckInputFile(path, problem))
  {
    return nullptr;
  }
  const std::string ext = Extension(path);
  if (ext != "ply" && ext != "vtp" && ext != "stl" && ext != "obj" && ext != "vtk")
  {
    problem = "unsupported file type '." + ext + "' (ply, vtp, stl, obj or vtk)";
    return nullptr;
  }
  vtkSmartPointer<vtkDataSet> data = ReadMeshFile(path, ext, problem);
  if (!data || !CheckMeshData(data, path, problem))
  {
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(data);
  if (!mesh)
  {
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputData(data);
    if (!UpdateReader(surface, path, problem))
    {
      return nullptr;
    }
    mesh = surface->GetOutput();
  }
  if (mesh->GetNumberOfCells() == 0)
  {
    problem = CannotRead(path, "it holds no cells: no surface to show");
    return nullptr;
  }
  return mesh;
}
