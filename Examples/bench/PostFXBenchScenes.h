/**
 * postfx-bench: the scenes measured (the default scene, the sample meshes,
 * and spheres of given triangle counts for the scaling sweep).
 */
#ifndef PostFXBenchScenes_h
#define PostFXBenchScenes_h

#include "PostFXBenchSettings.h"

#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkActor;

namespace PostFXBench
{
struct Scene
{
  std::string Name;
  vtkSmartPointer<vtkRenderer> Renderer;
  double Radius = 0.0;
  long Triangles = 0;
};

/** Apply `change` to every actor of `renderer`. */
void ForEachActor(vtkRenderer* renderer, const std::function<void(vtkActor*)>& change);

/** The triangles (polygons and strips) of the renderer's poly data actors. */
long CountTriangles(vtkRenderer* renderer);

/** The default scene, and unless --quick the sample meshes that can be read. */
std::vector<Scene> Scenes(const Settings& settings);

/**
 * The names --scenes accepts: the four benchmark scenes (default, bunny,
 * horse, human) and "boxes", boxes on a floor (vertical walls, concave
 * corners, a box on a box), held out of every default run: the scene the
 * Horizon tuning never saw (docs/benchmarks/targets.md).
 */
std::vector<std::string> SceneNames();

/** A floor and one sphere of about `triangles` triangles, for the scaling sweep. */
Scene TriangleScene(long triangles);
}

#endif
