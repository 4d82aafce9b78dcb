#include "PostFXPlyHeader.h"

#include "PostFXReadSupport.h"
#include "PostFXReadText.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

using namespace PostFXDemo;

PlyType PostFXDemo::PlyTypeFromName(const std::string& name)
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

int PostFXDemo::PlyTypeSize(PlyType type)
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

bool PostFXDemo::PlyIsReal(PlyType type)
{
  return type == PlyType::Float32 || type == PlyType::Float64;
}

// The header, line by line, strictly: "ply", a known format, elements with
// counts and typed properties, and end_header (VTK reads on without it).
bool PostFXDemo::ParsePlyHeader(std::istream& in, PlyHeader& header, std::string& why)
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

PostFXDemo::PlyRole PostFXDemo::RoleOf(const std::string& element, const PlyProperty& property)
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

const PostFXDemo::PlyProperty* PostFXDemo::FindProperty(const PlyElement& element, const char* name)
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
bool PostFXDemo::CheckPlyLayout(const PlyHeader& header, size_t& rowsEnd, std::string& why)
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
bool PostFXDemo::CheckPlyDeclaredSize(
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
