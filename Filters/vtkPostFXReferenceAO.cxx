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
  tracer.SetCamera(renderer->GetActiveCamera(), width, height);
  tracer.Radius = this->Radius;
  tracer.Rays = this->RaysPerPixel;
  tracer.Seed = this->Seed;

  this->TraceRows(width, height, 16,
    [&](vtkIdType pixel) { tracer.Trace(pixel, values.Occlusion[pixel], values.Covered[pixel]); });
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
