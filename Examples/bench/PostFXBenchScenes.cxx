#include "PostFXBenchScenes.h"

#include "PostFXDemoScene.h"
#include "PostFXMeshReader.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>
#include <iostream>

//------------------------------------------------------------------------------
void PostFXBench::ForEachActor(vtkRenderer* renderer, const std::function<void(vtkActor*)>& change)
{
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor())
  {
    change(actor);
  }
}

//------------------------------------------------------------------------------
long PostFXBench::CountTriangles(vtkRenderer* renderer)
{
  long count = 0;
  ForEachActor(renderer, [&count](vtkActor* actor) {
    if (auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper()))
    {
      mapper->Update();
      if (vtkPolyData* pd = mapper->GetInput())
      {
        count += pd->GetNumberOfPolys() + pd->GetNumberOfStrips();
      }
    }
  });
  return count;
}

//------------------------------------------------------------------------------
std::vector<std::string> PostFXBench::SceneNames()
{
  return { "default", "bunny", "horse", "human", "boxes" };
}

namespace
{
// Boxes on a floor: two that touch (concave vertical corners), a tall one, a
// flat one, and a small one on top of the largest (a box base off the floor).
vtkSmartPointer<vtkPolyData> Boxes()
{
  const double boxes[][6] = {
    { -1.6, -0.4, 0.0, 0.9, -0.6, 0.6 },  // large
    { -0.4, 0.3, 0.0, 0.6, 0.2, 0.9 },    // touching it: an L of walls
    { 0.8, 1.2, 0.0, 1.6, -0.9, -0.5 },   // tall
    { 0.6, 1.6, 0.0, 0.25, 0.4, 1.2 },    // flat
    { -1.3, -0.8, 0.9, 1.3, -0.3, 0.2 },  // on the large one
  };
  vtkNew<vtkAppendPolyData> append;
  for (const auto& b : boxes)
  {
    vtkNew<vtkCubeSource> cube; // per-face points: flat normals
    cube->SetBounds(b[0], b[1], b[2], b[3], b[4], b[5]);
    append->AddInputConnection(cube->GetOutputPort());
  }
  append->Update();
  return append->GetOutput();
}
}

//------------------------------------------------------------------------------
std::vector<PostFXBench::Scene> PostFXBench::Scenes(const Settings& settings)
{
  std::vector<std::string> wanted = settings.OnlyScenes;
  if (wanted.empty())
  {
    wanted = { "default" };
    if (!settings.Quick)
    {
      wanted.insert(wanted.end(), { "bunny", "horse", "human" });
    }
  }
  struct MeshScene
  {
    const char* Name;
    const char* File;
    int Up;
  };
  const MeshScene meshes[] = { { "bunny", "meshes/bunny.ply", 1 },
    { "horse", "meshes/horse.vtp", 2 }, { "human", "meshes/Human.vtp", 2 } };
  std::vector<Scene> scenes;
  for (const std::string& name : wanted)
  {
    Scene s;
    s.Name = name;
    s.Renderer = vtkSmartPointer<vtkRenderer>::New();
    if (name == "default")
    {
      s.Radius = PostFXDemo::BuildDefaultScene(s.Renderer);
    }
    else if (name == "boxes")
    {
      s.Radius = PostFXDemo::BuildMeshScene(s.Renderer, Boxes(), 1);
    }
    for (const MeshScene& m : meshes)
    {
      if (name != m.Name)
      {
        continue;
      }
      std::string problem;
      vtkSmartPointer<vtkPolyData> mesh =
        PostFXDemo::ReadMesh(settings.Data + "/" + m.File, problem);
      if (!mesh)
      {
        std::cerr << "postfx-bench: skipping " << m.Name << " (" << problem << ")\n";
        s.Renderer = nullptr;
        break;
      }
      s.Radius = PostFXDemo::BuildMeshScene(s.Renderer, mesh, m.Up);
    }
    if (s.Renderer)
    {
      scenes.push_back(s);
    }
  }
  return scenes;
}

//------------------------------------------------------------------------------
PostFXBench::Scene PostFXBench::TriangleScene(long triangles)
{
  Scene s;
  s.Name = "sphere-" + std::to_string(triangles);
  vtkNew<vtkSphereSource> sphere;
  const int resolution = std::max(8, static_cast<int>(std::sqrt(triangles / 2.0)));
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->SetRadius(1.0);
  sphere->SetCenter(0, 1, 0);
  sphere->Update();
  s.Renderer = vtkSmartPointer<vtkRenderer>::New();
  s.Radius = PostFXDemo::BuildMeshScene(s.Renderer, sphere->GetOutput(), 1);
  return s;
}
