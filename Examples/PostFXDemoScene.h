/**
 * The default PostFX example scene, built procedurally (no data files): spheres
 * and a box resting on a floor, a metaball isosurface of an analytic field,
 * and a bright emissive sphere whose HDR color (above 1) makes the bloom show.
 * Shared by postfx-view, the tests and the benchmarks.
 */
#ifndef PostFXDemoScene_h
#define PostFXDemoScene_h

class vtkPolyData;
class vtkRenderer;

namespace PostFXDemo
{
/**
 * Add the default scene's actors and camera to `renderer`. Returns the AO
 * radius (world units) that suits it.
 */
double BuildDefaultScene(vtkRenderer* renderer);

/**
 * Add `mesh` standing on a floor perpendicular to axis `up` (0 = x, 1 = y,
 * 2 = z), with a camera that frames it. Returns a suitable AO radius (a few
 * percent of the mesh's size).
 */
double BuildMeshScene(vtkRenderer* renderer, vtkPolyData* mesh, int up = 1);

/** The examples' light rig: a key scene light, and a dim headlight as fill. */
void AddLights(vtkRenderer* renderer, const double keyPosition[3], const double focalPoint[3]);
}

#endif
