#include "PostFXBenchScenes.h"

#include "PostFXDemoScene.h"
#include "PostFXMeshReader.h"

#include "vtkActor.h"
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
std::vector<PostFXBench::Scene> PostFXBench::Scenes(const Settings& settings)
{
  std::vector<Scene> scenes;
  {
    Scene s;
    s.Name = "default";
    s.Renderer = vtkSmartPointer<vtkRenderer>::New();
    s.Radius = PostFXDemo::BuildDefaultScene(s.Renderer);
    scenes.push_back(s);
  }
  if (settings.Quick)
  {
    return scenes;
  }
  struct MeshScene
  {
    const char* Name;
    const char* File;
    int Up;
  };
  for (const MeshScene& m : { MeshScene{ "bunny", "meshes/bunny.ply", 1 },
         MeshScene{ "horse", "meshes/horse.vtp", 2 }, MeshScene{ "human", "meshes/Human.vtp", 2 } })
  {
    std::string problem;
    vtkSmartPointer<vtkPolyData> mesh = PostFXDemo::ReadMesh(settings.Data + "/" + m.File, problem);
    if (!mesh)
    {
      std::cerr << "postfx-bench: skipping " << m.Name << " (" << problem << ")\n";
      continue;
    }
    Scene s;
    s.Name = m.Name;
    s.Renderer = vtkSmartPointer<vtkRenderer>::New();
    s.Radius = PostFXDemo::BuildMeshScene(s.Renderer, mesh, m.Up);
    scenes.push_back(s);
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
