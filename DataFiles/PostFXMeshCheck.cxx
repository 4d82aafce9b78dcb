#include "PostFXMeshCheck.h"

#include "PostFXReadSupport.h"
#include "PostFXReadText.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <limits>

namespace
{
using namespace PostFXDemo;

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
}

//------------------------------------------------------------------------------
bool PostFXDemo::CheckMeshData(vtkDataSet* data, const std::string& path, std::string& problem)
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
