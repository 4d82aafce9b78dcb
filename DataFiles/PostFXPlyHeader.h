/**
 * PLY header check, before VTK's vtkPLYReader reads the file: the header's
 * types, elements and properties, parsed strictly, the layout VTK can read,
 * and the least size the body can have. PostFXPlyCheck checks the body.
 */
#ifndef PostFXPlyHeader_h
#define PostFXPlyHeader_h

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace PostFXDemo
{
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

PlyType PlyTypeFromName(const std::string& name);
int PlyTypeSize(PlyType type);
bool PlyIsReal(PlyType type);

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
// What vtkPLYReader stores of a property, which the body check looks at.
enum class PlyRole
{
  Skipped,  // read and dropped (or a color byte: any value is fine)
  Finite,   // a coordinate, normal or texture coordinate: NaN or Inf refused
  Index,    // a face's vertex index: [0, vertices)
  Texcoords // a face's texture coordinates: a list of finite values
};

// The header, line by line, strictly: "ply", a known format, elements with
// counts and typed properties, and end_header (VTK reads on without it).
bool ParsePlyHeader(std::istream& in, PlyHeader& header, std::string& why);

PlyRole RoleOf(const std::string& element, const PlyProperty& property);
const PlyProperty* FindProperty(const PlyElement& element, const char* name);

// The layout vtkPLYReader can read: vertices with scalar x, y, z, then
// (optionally) faces with a list of integer vertex_indices. It reads only the
// rows of "vertex" and "face", in file order, so no other element may come
// before them. `rowsEnd` is the number of elements whose rows VTK reads.
bool CheckPlyLayout(const PlyHeader& header, size_t& rowsEnd, std::string& why);

// Lower bounds on the body: a binary row takes at least its scalars and list
// counts; an ASCII row at least two characters a value.
bool CheckPlyDeclaredSize(
  const PlyHeader& header, size_t rowsEnd, std::uint64_t bodyBytes, std::string& why);
}

#endif
