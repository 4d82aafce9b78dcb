#include "vtkPostFXScreenSpaceReferenceAO.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "vtkPostFXAOTracing.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPostFXScreenSpaceReferenceAO);
vtkCxxSetObjectMacro(vtkPostFXScreenSpaceReferenceAO, Camera, vtkCamera);

namespace
{
using glm::dvec3;
using namespace vtkPostFXAOTracing;

// Rays through the image, in view space, from the inverse projection.
struct ViewRays
{
  double ClipToView[16];
  int Width = 0, Height = 0;

  dvec3 Unproject(double x, double y, double z) const
  {
    const double ndc[4] = { x, y, z, 1.0 };
    glm::dvec4 view;
    vtkMatrix4x4::MultiplyPoint(this->ClipToView, ndc, glm::value_ptr(view));
    return dvec3(view) / view.w;
  }

  /** The point at view depth `d` (distance in front of the camera) on the ray through
   * the image point (u, v) in pixels (pixel centres at i + 1/2); also the ray. */
  dvec3 AtDepth(double u, double v, double d, dvec3& origin, dvec3& direction) const
  {
    const double x = 2.0 * u / this->Width - 1.0, y = 2.0 * v / this->Height - 1.0;
    origin = this->Unproject(x, y, -1.0);
    direction = this->Unproject(x, y, 1.0) - origin;
    const double t = (-d - origin.z) / direction.z; // view space looks down -z
    return origin + t * direction;
  }
};
}

//------------------------------------------------------------------------------
vtkPostFXScreenSpaceReferenceAO::vtkPostFXScreenSpaceReferenceAO() = default;

//------------------------------------------------------------------------------
vtkPostFXScreenSpaceReferenceAO::~vtkPostFXScreenSpaceReferenceAO()
{
  this->SetCamera(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkPostFXScreenSpaceReferenceAO::GetMTime()
{
  vtkMTimeType mtime = this->Superclass::GetMTime();
  return this->Camera ? std::max(mtime, this->Camera->GetMTime()) : mtime;
}

//------------------------------------------------------------------------------
int vtkPostFXScreenSpaceReferenceAO::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkPostFXScreenSpaceReferenceAO::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input || !this->Camera)
  {
    vtkErrorMacro(<< (input ? "No camera: call SetCamera() first." : "No input image."));
    return 0;
  }
  int dims[3];
  input->GetDimensions(dims);
  const int width = dims[0], height = dims[1];
  vtkDataArray* depths = input->GetPointData()->GetArray("ViewDepth");
  vtkDataArray* normals = input->GetPointData()->GetArray("Normals");
  if (width < 1 || height < 1 || dims[2] != 1 || !depths || !normals ||
    normals->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro("The input must be a 2D image with the point arrays \"ViewDepth\" (1 "
                  "component) and \"Normals\" (3 components).");
    return 0;
  }
  const vtkIdType pixels = static_cast<vtkIdType>(width) * height;
  const OcclusionImage values = AllocateOutput(output, width, height);

  ViewRays rays;
  rays.Width = width;
  rays.Height = height;
  vtkMatrix4x4* viewToClip =
    this->Camera->GetProjectionTransformMatrix(static_cast<double>(width) / height, -1.0, 1.0);
  vtkMatrix4x4::Invert(viewToClip->GetData(), rays.ClipToView);

  // One patch (4 corners, 2 triangles) per pixel with a depth, and each such
  // pixel's view position, unit normal (facing the camera, zero if unknown),
  // and the scale of its patch (for the ray offset).
  std::vector<dvec3> position(pixels), normal(pixels, dvec3(0.0));
  std::vector<double> scale(pixels, 0.0);
  // Behind the patches: a prism of the thickness, which need not reach further
  // than any ray can (the deepest surface plus the radius): that is infinite.
  double deepest = 0.0;
  for (vtkIdType pixel = 0; pixel < pixels; ++pixel)
  {
    const double d = depths->GetComponent(pixel, 0);
    deepest = std::isfinite(d) ? std::max(deepest, d) : deepest;
  }
  const double thickness = std::min(this->Thickness, deepest + 2.0 * this->Radius);
  // A second depth layer, where given, says how deep each pixel's solid is.
  vtkDataArray* secondDepths = input->GetPointData()->GetArray("SecondViewDepth");
  if (secondDepths && secondDepths->GetNumberOfTuples() != pixels)
  {
    vtkWarningMacro("\"SecondViewDepth\" does not have one value per pixel: ignored.");
    secondDepths = nullptr;
  }
  const bool solid = thickness > 0.0 || secondDepths;
  TriangleMesh mesh;
  mesh.Points.reserve((solid ? 8 : 4) * pixels);
  mesh.Triangles.reserve((solid ? 12 : 2) * pixels);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const vtkIdType pixel = static_cast<vtkIdType>(j) * width + i;
      const double d = depths->GetComponent(pixel, 0);
      if (!(d > 0.0) || !std::isfinite(d))
      {
        continue;
      }
      dvec3 origin, direction;
      const dvec3 p = rays.AtDepth(i + 0.5, j + 0.5, d, origin, direction);
      dvec3 n(normals->GetComponent(pixel, 0), normals->GetComponent(pixel, 1),
        normals->GetComponent(pixel, 2));
      const double length = glm::length(n);
      const bool known = length > 0.5 && std::isfinite(length);
      n = known ? n / length : dvec3(0.0);
      if (known && glm::dot(n, direction) > 0.0)
      {
        n = -n; // facing the camera, as the ray-traced reference's normal
      }
      // The corners of the footprint on the tangent plane (camera-facing plane
      // without a normal), at most 8 footprints from p.
      dvec3 flat[4], corners[4], deeper[4];
      const double cornerUV[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
      for (int c = 0; c < 4; ++c)
      {
        dvec3 o, dir;
        flat[c] = rays.AtDepth(i + cornerUV[c][0], j + cornerUV[c][1], d, o, dir);
        deeper[c] = dir / -dir.z; // one unit of view depth along the corner's ray
        corners[c] = flat[c];
        const double facing = glm::dot(n, dir);
        if (known && std::abs(facing) > 1e-12)
        {
          corners[c] = o + (glm::dot(n, p - o) / facing) * dir;
        }
      }
      const double footprint = std::max(glm::length(flat[2] - flat[0]), 1e-30);
      double patchScale = 0.0;
      for (int c = 0; c < 4; ++c)
      {
        const dvec3 offset = corners[c] - p;
        const double reach = glm::length(offset);
        if (!(reach <= 8.0 * footprint)) // grazing (or behind the camera): clamped
        {
          corners[c] =
            std::isfinite(reach) && reach > 0.0 ? p + (8.0 * footprint / reach) * offset : flat[c];
        }
        patchScale = std::max(patchScale, MaxAbs(corners[c] - p));
        mesh.Points.emplace_back(corners[c]);
      }
      const std::uint32_t first = static_cast<std::uint32_t>(mesh.Points.size() - 4);
      mesh.Triangles.emplace_back(first, first + 1, first + 2);
      mesh.Triangles.emplace_back(first, first + 2, first + 3);
      const double second = secondDepths ? secondDepths->GetComponent(pixel, 0) : 0.0;
      const double depthBehind = second > d && std::isfinite(second) ? second - d : thickness;
      if (solid && depthBehind > 0.0)
      {
        // The prism: the patch moved `depthBehind` deeper, and the four sides.
        for (int c = 0; c < 4; ++c)
        {
          mesh.Points.emplace_back(corners[c] + depthBehind * deeper[c]);
        }
        const std::uint32_t back = first + 4;
        mesh.Triangles.emplace_back(back, back + 2, back + 1);
        mesh.Triangles.emplace_back(back, back + 3, back + 2);
        for (std::uint32_t c = 0; c < 4; ++c)
        {
          const std::uint32_t next = (c + 1) % 4;
          mesh.Triangles.emplace_back(first + c, back + c, back + next);
          mesh.Triangles.emplace_back(first + c, back + next, first + next);
        }
      }
      position[pixel] = p;
      normal[pixel] = n;
      scale[pixel] = std::max({ MaxAbs(p), glm::length(p - origin), patchScale });
    }
  }
  if (mesh.Triangles.empty())
  {
    return 1; // nothing drawn: nothing covered
  }
  EmbreeScene bvh;
  if (!bvh.Build(mesh))
  {
    vtkErrorMacro("Embree could not build the G-buffer's scene: " << bvh.GetError());
    return 0;
  }

  const double radius = this->Radius;
  const int count = this->RaysPerPixel;
  const unsigned int seed = this->Seed;
  RTCScene scene = bvh.Get();
  this->TraceRows(width, height, 16, [&](vtkIdType pixel) {
    const dvec3& n = normal[pixel];
    if (n == dvec3(0.0))
    {
      return; // no depth, or no normal: not covered
    }
    values.Covered[pixel] = 1;
    if (radius <= 0.0)
    {
      return;
    }
    // The reference's offset (docs/algorithms.md, "Ray offset").
    const double epsilon = 1e-4 * radius + 0x1.0p-20 * scale[pixel];
    const int hits =
      CountOccludingRays(scene, position[pixel] + epsilon * n, n, radius, count, seed, pixel);
    values.Occlusion[pixel] = static_cast<float>(static_cast<double>(hits) / count);
  });
  return 1;
}

//------------------------------------------------------------------------------
void vtkPostFXScreenSpaceReferenceAO::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  PrintObject(os, indent, "Camera", this->Camera);
  os << indent << "Thickness: " << this->Thickness << "\n";
}
