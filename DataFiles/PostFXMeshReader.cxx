#include "PostFXMeshReader.h"

#include "PostFXLegacyFile.h"
#include "PostFXMeshCheck.h"
#include "PostFXObjCheck.h"
#include "PostFXPlyCheck.h"
#include "PostFXReadSupport.h"
#include "PostFXReadText.h"
#include "PostFXStlCheck.h"

#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"

#include <string>

namespace
{
using namespace PostFXDemo;

//==============================================================================
// One reader per extension, after the file check that protects it.
template <typename Reader>
vtkSmartPointer<vtkDataSet> RunReader(const std::string& path, std::string& problem)
{
  return ReadWith<Reader, vtkDataSet>(path, "dataset", problem);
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
