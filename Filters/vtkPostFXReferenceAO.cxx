#include "vtkPostFXReferenceAO.h"

#include "vtkActor.h"
#include "vtkAssemblyNode.h"
#include "vtkAssemblyPath.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTriangleFilter.h"

#include "vtkPostFXAOTracing.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPostFXReferenceAO);
vtkCxxSetObjectMacro(vtkPostFXReferenceAO, Renderer, vtkRenderer);

namespace
{
using glm::dvec3;
using namespace vtkPostFXAOTracing;

/**
 * Calls visit(actor, matrix) for every visible actor of the renderer, parts of
 * assemblies included, with the matrix from the actor's coordinates to world.
 */
template <typename Visit>
void ForEachVisibleActor(vtkRenderer* renderer, Visit&& visit)
{
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (!prop->GetVisibility())
    {
      continue;
    }
    prop->InitPathTraversal();
    while (vtkAssemblyPath* path = prop->GetNextPath())
    {
      vtkAssemblyNode* node = path->GetLastNode();
      auto* actor = vtkActor::SafeDownCast(node->GetViewProp());
      if (actor && actor->GetVisibility())
      {
        // Assemblies store the composed matrix in the path; a lone actor's
        // path has none and its own matrix is the whole transform.
        visit(actor, node->GetMatrix() ? node->GetMatrix() : actor->GetMatrix());
      }
    }
  }
}

/** Traces one pixel: its primary ray, then the occlusion rays from the point it hits. */
struct PixelTracer
{
  RTCScene Scene;
  const TriangleMesh* Mesh;
  double NDCToWorld[16];
  int Width;
  int Height;
  double Radius;
  int Rays;
  unsigned int Seed;

  /**
   * World position of the normalized device coordinates (x, y, z). The product
   * is VTK's, like the inverse: GLM's mat4 * vec4 adds the four terms pairwise,
   * which would move the rays by an ulp (docs/design.md, "Dependencies").
   */
  dvec3 Unproject(double x, double y, double z) const
  {
    const double ndc[4] = { x, y, z, 1.0 };
    glm::dvec4 world;
    vtkMatrix4x4::MultiplyPoint(this->NDCToWorld, ndc, glm::value_ptr(world));
    return dvec3(world) / world.w;
  }

  void Trace(vtkIdType pixel, float& occlusion, unsigned char& covered) const
  {
    const int i = static_cast<int>(pixel % this->Width);
    const int j = static_cast<int>(pixel / this->Width);
    const double x = 2.0 * (i + 0.5) / this->Width - 1.0;
    const double y = 2.0 * (j + 0.5) / this->Height - 1.0;
    // From the near to the far clipping plane, as the GPU sees it.
    const dvec3 origin = this->Unproject(x, y, -1.0);
    const dvec3 segment = this->Unproject(x, y, 1.0) - origin;
    const double length = glm::length(segment);
    if (!(length > 0.0) || !std::isfinite(length))
    {
      return;
    }
    const dvec3 direction = glm::normalize(segment);

    RTCRayHit primary;
    SetRay(primary.ray, origin, direction, length);
    primary.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    primary.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    Intersect(this->Scene, primary);
    if (primary.hit.geomID == RTC_INVALID_GEOMETRY_ID)
    {
      return;
    }
    covered = 1;

    const dvec3 geometric(primary.hit.Ng_x, primary.hit.Ng_y, primary.hit.Ng_z);
    const double normalLength = glm::length(geometric);
    if (!(normalLength > 0.0) || this->Radius <= 0.0)
    {
      return; // no usable normal, or no radius: no occlusion
    }
    // Unit length, turned to face the viewer (the sign taken before scaling).
    const double facing = glm::dot(geometric, direction) > 0.0 ? -1.0 : 1.0;
    const dvec3 normal = (facing / normalLength) * geometric;
    const double t = primary.ray.tfar;
    const dvec3 p = origin + t * direction;

    // Lift the occlusion rays off the surface so that they cannot hit the
    // triangle they start on. Embree works in float: the hit point, and each
    // ray's test against its own triangle, are off by about a float ulp
    // (2^-23 relative) of the coordinates involved: p, the distance travelled
    // from the camera, and the triangle's vertices relative to p (a large
    // triangle is only as precise as its corners). Self-hits were measured to
    // start below 2^-23 times that scale (planes far from the origin, huge
    // triangles); 2^-20 leaves a factor 8. The 1e-4 Radius term covers scenes
    // where all of those are tiny. Geometry closer to p than epsilon is
    // ignored, a change in AO of order epsilon / Radius.
    double scale = std::max(MaxAbs(p), t);
    for (int corner = 0; corner < 3; ++corner)
    {
      scale = std::max(scale, MaxAbs(this->Mesh->Vertex(primary.hit.primID, corner) - p));
    }
    const double epsilon = 1e-4 * this->Radius + 0x1.0p-20 * scale;
    const dvec3 start = p + epsilon * normal;

    const int hits =
      CountOccludingRays(this->Scene, start, normal, this->Radius, this->Rays, this->Seed, pixel);
    occlusion = static_cast<float>(static_cast<double>(hits) / this->Rays);
  }
};
}

//------------------------------------------------------------------------------
vtkPostFXReferenceAO::vtkPostFXReferenceAO()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkPostFXReferenceAO::~vtkPostFXReferenceAO()
{
  this->SetRenderer(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkPostFXReferenceAO::GetMTime()
{
  vtkMTimeType mtime = this->Superclass::GetMTime();
  vtkRenderer* renderer = this->Renderer;
  if (!renderer)
  {
    return mtime;
  }
  auto include = [&mtime](vtkMTimeType t) { mtime = std::max(mtime, t); };
  include(renderer->GetMTime());
  include(renderer->GetViewProps()->GetMTime()); // props added or removed
  if (renderer->IsActiveCameraCreated())
  {
    include(renderer->GetActiveCamera()->GetMTime());
  }
  if (this->ImageSize[0] == 0 && this->ImageSize[1] == 0 && renderer->GetRenderWindow())
  {
    include(renderer->GetRenderWindow()->GetMTime()); // the size follows the window
  }
  // A prop's MTime covers its visibility, transform, property and assembly parts.
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    include(prop->GetMTime());
  }
  // A mapper's pipeline MTime covers the mapper and everything upstream of it.
  ForEachVisibleActor(renderer, [&include](vtkActor* actor, vtkMatrix4x4*) {
    vtkMapper* mapper = actor->GetMapper();
    auto* pipeline =
      mapper ? vtkDemandDrivenPipeline::SafeDownCast(mapper->GetExecutive()) : nullptr;
    if (pipeline && pipeline->UpdatePipelineMTime())
    {
      include(pipeline->GetPipelineMTime());
    }
  });
  return mtime;
}

//------------------------------------------------------------------------------
bool vtkPostFXReferenceAO::ResolveImageSize(int size[2])
{
  if (!this->Renderer)
  {
    vtkErrorMacro("No renderer: call SetRenderer() first.");
    return false;
  }
  if (!this->Renderer->IsActiveCameraCreated())
  {
    vtkErrorMacro("The renderer has no active camera: set one with SetActiveCamera().");
    return false;
  }
  size[0] = this->ImageSize[0];
  size[1] = this->ImageSize[1];
  if (size[0] == 0 && size[1] == 0)
  {
    if (!this->Renderer->GetRenderWindow())
    {
      vtkErrorMacro("ImageSize is 0x0 (the viewport's size) but the renderer has no render "
                    "window: add it to one, or call SetImageSize().");
      return false;
    }
    this->Renderer->GetTiledSize(&size[0], &size[1]);
  }
  if (size[0] <= 0 || size[1] <= 0)
  {
    vtkErrorMacro("Image size " << size[0] << "x" << size[1]
                                << " has no pixels: both dimensions must be positive (or both 0 "
                                   "for the viewport's size).");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkPostFXReferenceAO::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  int size[2];
  if (!this->ResolveImageSize(size))
  {
    return 0;
  }
  SetOutputImageInformation(outputVector->GetInformationObject(0), size[0], size[1]);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPostFXReferenceAO::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const OcclusionImage values = AllocateOutput(outputVector);
  const int width = values.Width, height = values.Height;

  vtkRenderer* renderer = this->Renderer;
  if (!renderer || !renderer->IsActiveCameraCreated())
  {
    vtkErrorMacro("No renderer or no active camera."); // RequestInformation said which
    return 0;
  }

  TriangleMesh mesh;
  bool indicesFit = true;
  ForEachVisibleActor(renderer, [&](vtkActor* actor, vtkMatrix4x4* toWorld) {
    auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
    if (!mapper || actor->GetProperty()->GetOpacity() < 1.0)
    {
      return; // not polygonal, or translucent: see the class documentation
    }
    if (mapper->GetNumberOfInputConnections(0) > 0)
    {
      mapper->Update(); // a Render() would have done it
    }
    if (vtkPolyData* input = mapper->GetInput())
    {
      indicesFit = mesh.Append(input, toWorld) && indicesFit;
    }
  });
  if (!indicesFit)
  {
    vtkErrorMacro("The scene has more than 2^32 vertices, more than Embree's indices address.");
    return 0;
  }
  if (mesh.Triangles.empty())
  {
    vtkWarningMacro("The renderer has no opaque polygonal geometry: the image is empty "
                    "(no occlusion, nothing covered).");
    return 1;
  }

  EmbreeScene bvh;
  if (!bvh.Build(mesh))
  {
    vtkErrorMacro("Embree could not build the scene: " << bvh.GetError());
    return 0;
  }

  PixelTracer tracer;
  tracer.Scene = bvh.Get();
  tracer.Mesh = &mesh;
  vtkMatrix4x4* worldToNDC = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    static_cast<double>(width) / height, -1.0, 1.0);
  vtkMatrix4x4::Invert(worldToNDC->GetData(), tracer.NDCToWorld);
  tracer.Width = width;
  tracer.Height = height;
  tracer.Radius = this->Radius;
  tracer.Rays = this->RaysPerPixel;
  tracer.Seed = this->Seed;

  this->TraceRows(width, height, 16, [&](vtkIdType pixel) {
    tracer.Trace(pixel, values.Occlusion[pixel], values.Covered[pixel]);
  });
  return 1;
}

//------------------------------------------------------------------------------
void vtkPostFXReferenceAO::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  PrintObject(os, indent, "Renderer", this->Renderer);
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1]
     << (this->ImageSize[0] == 0 && this->ImageSize[1] == 0 ? " (the viewport's size)\n" : "\n");
}
