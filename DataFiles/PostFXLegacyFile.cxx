#include "PostFXLegacyFile.h"

#include "PostFXLegacyScanner.h"
#include "PostFXReadSupport.h"
#include "PostFXReadText.h"

#include <cstdint>
#include <cstdlib>
#include <vector>

namespace
{
using namespace PostFXDemo;

// The pre-5.0 cell layout, [n, id_1 .. id_n] per cell: `cells` cells, every
// id a point. vtkCellArray::ImportLegacyFormat trusts each n.
bool CheckLegacyCellList(const std::vector<std::int64_t>& list, std::uint64_t cells,
  std::uint64_t points, std::string& why)
{
  std::uint64_t found = 0;
  for (size_t at = 0; at < list.size(); ++found)
  {
    const std::int64_t n = list[at++];
    if (n < 0 || static_cast<std::uint64_t>(n) > list.size() - at)
    {
      why = "cell " + std::to_string(found) + " declares " + std::to_string(n) +
        " points, more than its list holds";
      return false;
    }
    for (std::int64_t k = 0; k < n; ++k, ++at)
    {
      if (list[at] < 0 || static_cast<std::uint64_t>(list[at]) >= points)
      {
        why = "cell " + std::to_string(found) + " names point " + std::to_string(list[at]) +
          " of " + std::to_string(points);
        return false;
      }
    }
  }
  if (found != cells)
  {
    why = "its cell list holds " + std::to_string(found) + " cells, not the " +
      std::to_string(cells) + " it declares";
    return false;
  }
  return true;
}

// What the walk has learnt so far.
struct LegacyState
{
  int MajorVersion = 0;
  std::string Dataset;
  std::uint64_t Points = 0;
  bool HasPoints = false;
  std::uint64_t Cells = 0;
  std::uint64_t Dimensions[3] = { 0, 0, 0 };
  bool HasDimensions = false;
  std::uint64_t AttributeCount = 0; // the tuples of POINT_DATA or CELL_DATA
  bool HasPointData = false;
};

// "POLYGONS n size" (or CELLS, LINES, ...): the pre-5.0 list, or the 5.x
// OFFSETS and CONNECTIVITY arrays (their contents are checked after reading).
bool CheckLegacyCells(LegacyScanner& scan, LegacyState& state, std::string& why)
{
  std::uint64_t first = 0, second = 0;
  if (!scan.Count(first) || !scan.Count(second))
  {
    why = "a cell section has no counts";
    return false;
  }
  if (state.MajorVersion < 5)
  {
    std::vector<std::int64_t> list;
    if (!scan.Block(second, "int", why, &list) ||
      !CheckLegacyCellList(list, first, state.Points, why))
    {
      return false;
    }
    state.Cells += first;
    return true;
  }
  if (first < 1) // vtkDataReader::ReadCells reads no arrays for no offsets
  {
    return true;
  }
  std::string keyword, type;
  if (!scan.Word(keyword) || Lower(keyword) != "offsets" || !scan.Word(type) ||
    !scan.Block(first, type, why) || !scan.Word(keyword) || Lower(keyword) != "connectivity" ||
    !scan.Word(type) || !scan.Block(second, type, why))
  {
    if (why.empty())
    {
      why = "a cell section lacks its OFFSETS or CONNECTIVITY array";
    }
    return false;
  }
  state.Cells += first - 1;
  return true;
}

// One attribute or field array: NAME [args] then its block, count tuples.
bool CheckLegacyAttribute(
  LegacyScanner& scan, const std::string& keyword, std::uint64_t tuples, std::string& why)
{
  std::string name, type, word;
  std::uint64_t components = 1;
  if (keyword == "scalars")
  {
    // SCALARS name type [components] LOOKUP_TABLE table
    if (!scan.Word(name) || !scan.Word(type) || !scan.Word(word))
    {
      why = "a SCALARS line is incomplete";
      return false;
    }
    if (Lower(word) != "lookup_table")
    {
      char* end = nullptr;
      components = std::strtoull(word.c_str(), &end, 10);
      if (*end != '\0' || components < 1 || components > 4 || !scan.Word(word))
      {
        why = "a SCALARS line has a bad component count '" + word + "'";
        return false;
      }
    }
    if (Lower(word) != "lookup_table" || !scan.Word(word))
    {
      why = "a SCALARS line has no LOOKUP_TABLE";
      return false;
    }
  }
  else if (keyword == "color_scalars")
  {
    if (!scan.Word(name) || !scan.Count(components) || components < 1 || components > 4)
    {
      why = "a COLOR_SCALARS line is incomplete";
      return false;
    }
    type = scan.Binary ? "unsigned_char" : "float";
  }
  else if (keyword == "lookup_table")
  {
    if (!scan.Word(name) || !scan.Count(tuples))
    {
      why = "a LOOKUP_TABLE line is incomplete";
      return false;
    }
    components = 4;
    type = scan.Binary ? "unsigned_char" : "float";
  }
  else if (keyword == "texture_coordinates")
  {
    if (!scan.Word(name) || !scan.Count(components) || components < 1 || components > 3 ||
      !scan.Word(type))
    {
      why = "a TEXTURE_COORDINATES line is incomplete";
      return false;
    }
  }
  else // vectors, normals, tensors, tensors6, global_ids, pedigree_ids
  {
    if (!scan.Word(name) || !scan.Word(type))
    {
      why = "a " + keyword + " line is incomplete";
      return false;
    }
    components = keyword == "vectors" || keyword == "normals" ? 3
      : keyword == "tensors"                                  ? 9
      : keyword == "tensors6"                                 ? 6
                                                              : 1;
  }
  return scan.Block(PostFXDemo::SaturatingProduct({ tuples, components }), type, why);
}

// METADATA after an array: lines up to a blank one (vtkDataReader::ReadArray).
void SkipLegacyMetaData(LegacyScanner& scan)
{
  std::string line;
  scan.Line(line); // the rest of the METADATA line
  while (scan.Line(line) && !line.empty())
  {}
}

// FIELD name n, then n arrays "NAME components tuples type" (or NULL_ARRAY).
bool CheckLegacyField(LegacyScanner& scan, std::string& why)
{
  std::string name, array, type;
  std::uint64_t arrays = 0;
  if (!scan.Word(name) || !scan.Count(arrays))
  {
    why = "a FIELD line is incomplete";
    return false;
  }
  for (std::uint64_t i = 0; i < arrays; ++i)
  {
    std::uint64_t components = 0, tuples = 0;
    if (!scan.Word(array))
    {
      why = "the file ends inside FIELD " + name;
      return false;
    }
    if (array == "NULL_ARRAY")
    {
      continue;
    }
    if (Lower(array) == "metadata") // belongs to the array before
    {
      --i;
      SkipLegacyMetaData(scan);
      continue;
    }
    if (!scan.Count(components) || !scan.Count(tuples) || !scan.Word(type))
    {
      why = "field array '" + array + "' has no component count, tuple count or type";
      return false;
    }
    if (!scan.Block(PostFXDemo::SaturatingProduct({ components, tuples }), type, why))
    {
      return false;
    }
  }
  return true;
}

bool CheckLegacyHeader(LegacyScanner& scan, LegacyState& state, std::string& why)
{
  std::string line, word;
  if (!scan.Line(line) || line.rfind("# vtk DataFile Version", 0) != 0)
  {
    why = "it does not start with '# vtk DataFile Version'";
    return false;
  }
  state.MajorVersion = std::atoi(line.c_str() + 22);
  if (!scan.Line(line) || !scan.Word(word))
  {
    why = "the file ends inside its header";
    return false;
  }
  word = Lower(word);
  if (word.rfind("ascii", 0) != 0 && word.rfind("binary", 0) != 0)
  {
    why = "its third line says '" + word.substr(0, 20) + "', not ASCII or BINARY";
    return false;
  }
  scan.Binary = word.rfind("binary", 0) == 0;
  if (!scan.Word(word) || Lower(word) != "dataset" || !scan.Word(state.Dataset))
  {
    why = "it holds no DATASET";
    return false;
  }
  state.Dataset = Lower(state.Dataset);
  if (state.Dataset != "polydata" && state.Dataset != "unstructured_grid" &&
    state.Dataset != "structured_grid" && state.Dataset != "rectilinear_grid" &&
    state.Dataset != "structured_points")
  {
    why = "its dataset type '" + state.Dataset + "' is not one postfx-view reads";
    return false;
  }
  return true;
}

std::uint64_t StructuredPoints(const LegacyState& state)
{
  return PostFXDemo::SaturatingProduct(
    { state.Dimensions[0], state.Dimensions[1], state.Dimensions[2] });
}

std::uint64_t StructuredCells(const LegacyState& state)
{
  std::uint64_t cells = 1;
  for (std::uint64_t d : state.Dimensions)
  {
    cells = PostFXDemo::SaturatingProduct({ cells, d > 1 ? d - 1 : 1 });
  }
  return cells;
}
}

//------------------------------------------------------------------------------
bool PostFXDemo::CheckLegacyFile(const std::string& path, std::string& problem)
{
  LegacyScanner scan(path);
  LegacyState state;
  std::string why;
  if (!CheckLegacyHeader(scan, state, why))
  {
    problem = CannotRead(path, why);
    return false;
  }
  const bool structured = state.Dataset == "structured_points" ||
    state.Dataset == "structured_grid" || state.Dataset == "rectilinear_grid";
  std::string word;
  while (scan.Word(word))
  {
    const std::string keyword = Lower(word);
    bool ok = true;
    std::uint64_t count = 0;
    if (keyword == "dimensions")
    {
      for (std::uint64_t& d : state.Dimensions)
      {
        ok = ok && scan.Count(d) && d > 0;
      }
      state.HasDimensions = ok;
      why = ok ? "" : "its DIMENSIONS are not three positive integers";
    }
    else if (keyword == "spacing" || keyword == "aspect_ratio" || keyword == "origin")
    {
      ok = scan.Number() && scan.Number() && scan.Number();
      why = ok ? "" : "its " + word + " is not three numbers";
    }
    else if (keyword == "points" || keyword == "x_coordinates" || keyword == "y_coordinates" ||
      keyword == "z_coordinates")
    {
      std::string type;
      ok = scan.Count(count) && scan.Word(type);
      why = ok ? "" : "its " + word + " line has no count or type";
      const bool points = keyword == "points";
      const std::uint64_t expected =
        points ? StructuredPoints(state) : state.Dimensions[keyword[0] - 'x'];
      if (ok && structured && state.HasDimensions && count != expected)
      {
        ok = false;
        why = word + " " + std::to_string(count) + " does not match its DIMENSIONS";
      }
      ok = ok && scan.Block(points ? SaturatingProduct({ count, 3 }) : count, type, why);
      if (points)
      {
        state.Points = count;
        state.HasPoints = true;
      }
    }
    else if (keyword == "vertices" || keyword == "lines" || keyword == "polygons" ||
      keyword == "triangle_strips" || keyword == "cells")
    {
      ok = CheckLegacyCells(scan, state, why);
    }
    else if (keyword == "cell_types")
    {
      ok = scan.Count(count) && scan.Block(count, "int", why);
      if (ok && count != state.Cells)
      {
        ok = false;
        why = "CELL_TYPES " + std::to_string(count) + " does not match its " +
          std::to_string(state.Cells) + " cells";
      }
    }
    else if (keyword == "point_data" || keyword == "cell_data")
    {
      const bool pointData = keyword == "point_data";
      const std::uint64_t expected = pointData
        ? (structured && state.HasDimensions ? StructuredPoints(state) : state.Points)
        : (structured && state.HasDimensions ? StructuredCells(state) : state.Cells);
      ok = scan.Count(state.AttributeCount) && state.AttributeCount == expected;
      state.HasPointData = state.HasPointData || pointData;
      why = ok ? ""
               : word + " " + std::to_string(state.AttributeCount) + " does not match its " +
          std::to_string(expected) + (pointData ? " points" : " cells");
    }
    else if (keyword == "scalars" || keyword == "color_scalars" || keyword == "lookup_table" ||
      keyword == "vectors" || keyword == "normals" || keyword == "tensors" ||
      keyword == "tensors6" || keyword == "texture_coordinates" || keyword == "global_ids" ||
      keyword == "pedigree_ids")
    {
      ok = CheckLegacyAttribute(scan, keyword, state.AttributeCount, why);
    }
    else if (keyword == "field")
    {
      ok = CheckLegacyField(scan, why);
    }
    else if (keyword == "metadata")
    {
      SkipLegacyMetaData(scan);
    }
    else
    {
      ok = false;
      why = "'" + word.substr(0, 30) + "' stands where a section keyword belongs";
    }
    if (!ok)
    {
      problem = CannotRead(path, why);
      return false;
    }
  }
  if (state.Dataset != "structured_points" && state.Dataset != "rectilinear_grid" &&
    !state.HasPoints)
  {
    problem = CannotRead(path, "it holds no POINTS");
    return false;
  }
  if (state.Dataset == "structured_points" && (!state.HasDimensions || !state.HasPointData))
  {
    problem = CannotRead(path, "its structured points have no DIMENSIONS or no POINT_DATA");
    return false;
  }
  return true;
}
