// A volume that is a solid box (opacity 1 inside) resting on a mesh floor must
// enter the G-buffer like a mesh box of the same size: its view depth matches
// the mesh box's within the ray caster's sample distance, and the contact
// darkening it casts on the floor matches the mesh box's; the same holds for
// the box cut by a clipping plane and by the mapper's cropping, cut faces
// included. A volume with zero opacity everywhere writes no depth and gets no AO.
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCubeSource.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXMath.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
// The box [-1, 1] x [0, 1.5] x [-1, 1] on the floor y = 0.
const double BoxBounds[6] = { -1.0, 1.0, 0.0, 1.5, -1.0, 1.0 };
const double Spacing = 0.05;
const double SampleDistance = 0.01;
const double Radius = 0.6;
const int Width = 320, Height = 240;
// Clipped and cropped boxes: measured mean depth error 0.0013 (clip) and 0.0022
// (crop: the mapper skips cropped samples, so the crossing on a cropped face
// is only known to the sample before it), max 0.030 and 0.019 on the edges.
const double CutMeanDepthBound = 0.4 * SampleDistance;
const double CutMaxDepthBound = 0.75 * Spacing;

vtkSmartPointer<vtkActor> BoxMesh(const double bounds[6])
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(bounds);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  return actor.Get();
}

struct Capture
{
  vtkNew<vtkImageData> ViewDepth;
  vtkNew<vtkImageData> Occlusion;
};

// Renders the floor plus `box` (nullptr: the floor alone) with Horizon AO.
void Render(vtkRenderWindow* window, vtkRenderer* renderer, vtkProp* box, Capture& out)
{
  renderer->RemoveAllViewProps();
  const double floorOrigin[3] = { -6, 0, -6 }, floorP1[3] = { 6, 0, -6 }, floorP2[3] = { -6, 0, 6 };
  renderer->AddActor(PostFXTest::MakePlane(floorOrigin, floorP1, floorP2));
  if (box)
  {
    renderer->AddViewProp(box);
  }
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetDelegatePass(steps);
  ao->SetMethod(vtkPostFXSSAOPass::Horizon);
  ao->SetRadius(Radius);
  renderer->SetPass(ao);
  window->Render();
  ao->ReadOcclusion(out.Occlusion);
  ao->GetGBuffer()->ReadViewDepth(out.ViewDepth);
  renderer->SetPass(nullptr);
  ao->ReleaseGraphicsResources(window);
}

float Value(vtkImageData* image, int x, int y)
{
  return static_cast<float*>(image->GetScalarPointer())[y * Width + x];
}

// World position of the surface seen at pixel (x, y) at view depth d.
void WorldPoint(vtkRenderer* renderer, int x, int y, double d, double world[3])
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const vtkPostFXMath::Projection p = vtkPostFXMath::ProjectionFromMatrix(
    camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1));
  double view[4] = { 0, 0, 0, 1 };
  vtkPostFXMath::ViewPositionAtDistance(p, (x + 0.5) / Width, (y + 0.5) / Height, d, view);
  vtkNew<vtkMatrix4x4> viewToWorld;
  vtkMatrix4x4::Invert(camera->GetViewTransformMatrix(), viewToWorld);
  double w[4];
  viewToWorld->MultiplyPoint(view, w);
  world[0] = w[0];
  world[1] = w[1];
  world[2] = w[2];
}

// Distance in the floor plane from (x, z) to the footprint of a box.
double FootprintDistance(const double bounds[6], double x, double z)
{
  const double dx = std::max({ bounds[0] - x, x - bounds[1], 0.0 });
  const double dz = std::max({ bounds[4] - z, z - bounds[5], 0.0 });
  return std::sqrt(dx * dx + dz * dz);
}

struct Comparison
{
  double MaxDepthError = 0.0, MeanDepthError = 0.0;
  long BoxPixels = 0;
  double MeshBand = 0.0, VolumeBand = 0.0, BandDifference = 0.0;
  long BandPixels = 0;
};

// The volume's capture against the mesh box of `bounds`: view depth on the
// box away from silhouettes (all 3x3 neighbours on the box), and AO in the
// contact band (floor points within the AO radius of the box's footprint).
Comparison Compare(vtkRenderer* renderer, const double bounds[6], const Capture& floorOnly,
  const Capture& meshBox, const Capture& volumeBox)
{
  Comparison c;
  double sumDepthError = 0.0;
  for (int y = 1; y < Height - 1; ++y)
  {
    for (int x = 1; x < Width - 1; ++x)
    {
      bool interior = true;
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          const float mesh = Value(meshBox.ViewDepth, x + dx, y + dy);
          interior = interior && mesh > 0.f &&
            std::fabs(mesh - Value(floorOnly.ViewDepth, x + dx, y + dy)) > 1e-3f;
        }
      }
      const float meshDepth = Value(meshBox.ViewDepth, x, y);
      if (interior)
      {
        const double error = std::fabs(Value(volumeBox.ViewDepth, x, y) - meshDepth);
        c.MaxDepthError = std::max(c.MaxDepthError, error);
        sumDepthError += error;
        ++c.BoxPixels;
        continue;
      }
      if (meshDepth <= 0.f || std::fabs(meshDepth - Value(floorOnly.ViewDepth, x, y)) > 1e-4f)
      {
        continue; // background or box
      }
      double world[3];
      WorldPoint(renderer, x, y, meshDepth, world);
      const double distance = FootprintDistance(bounds, world[0], world[2]);
      if (distance > 0.02 && distance < Radius)
      {
        c.MeshBand += Value(meshBox.Occlusion, x, y);
        c.VolumeBand += Value(volumeBox.Occlusion, x, y);
        c.BandDifference +=
          std::fabs(Value(meshBox.Occlusion, x, y) - Value(volumeBox.Occlusion, x, y));
        ++c.BandPixels;
      }
    }
  }
  c.MeanDepthError = c.BoxPixels ? sumDepthError / c.BoxPixels : 1e30;
  c.MeshBand /= std::max(c.BandPixels, 1L);
  c.VolumeBand /= std::max(c.BandPixels, 1L);
  c.BandDifference /= std::max(c.BandPixels, 1L);
  return c;
}
}

int TestVolumeBoxMatchesMeshBox(int, char*[])
{
  vtkNew<vtkRenderer> renderer;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(3.5, 4.0, 6.0);
  camera->SetFocalPoint(0, 0.5, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetClippingRange(1.0, 30.0);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, Width, Height);

  Capture floorOnly, meshBox, volumeBox, clearVolume;
  Render(window, renderer, nullptr, floorOnly);
  Render(window, renderer, BoxMesh(BoxBounds), meshBox);
  Render(window, renderer, PostFXTest::MakeBoxVolume(BoxBounds, Spacing, 1.0, SampleDistance),
    volumeBox);
  Render(window, renderer, PostFXTest::MakeBoxVolume(BoxBounds, Spacing, 0.0, SampleDistance),
    clearVolume);
  const Comparison whole = Compare(renderer, BoxBounds, floorOnly, meshBox, volumeBox);
  std::printf("box pixels %ld: view depth error max %.5f, mean %.5f (sample distance %.3f)\n",
    whole.BoxPixels, whole.MaxDepthError, whole.MeanDepthError, SampleDistance);
  std::printf("contact band %ld pixels: mean AO mesh box %.4f, volume box %.4f, mean |diff| %.4f\n",
    whole.BandPixels, whole.MeshBand, whole.VolumeBand, whole.BandDifference);

  double clearDepthError = 0.0, clearOcclusionError = 0.0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      clearDepthError = std::max(clearDepthError,
        static_cast<double>(
          std::fabs(Value(clearVolume.ViewDepth, x, y) - Value(floorOnly.ViewDepth, x, y))));
      clearOcclusionError = std::max(clearOcclusionError,
        static_cast<double>(
          std::fabs(Value(clearVolume.Occlusion, x, y) - Value(floorOnly.Occlusion, x, y))));
    }
  }
  std::printf("transparent volume vs floor only: max view depth diff %g, max AO diff %g\n",
    clearDepthError, clearOcclusionError);

  // The front half (z > 0) cut off by a clipping plane, and the left half
  // (x < 0) kept by the mapper's cropping: each must match the mesh box of the
  // part that remains, cut faces included.
  const double clippedBounds[6] = { -1.0, 1.0, 0.0, 1.5, -1.0, 0.0 };
  vtkSmartPointer<vtkVolume> clipped =
    PostFXTest::MakeBoxVolume(BoxBounds, Spacing, 1.0, SampleDistance);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0, 0, 0);
  plane->SetNormal(0, 0, -1); // keeps z <= 0
  clipped->GetMapper()->AddClippingPlane(plane);
  Capture clippedMesh, clippedVolume;
  Render(window, renderer, BoxMesh(clippedBounds), clippedMesh);
  Render(window, renderer, clipped, clippedVolume);
  const Comparison clip = Compare(renderer, clippedBounds, floorOnly, clippedMesh, clippedVolume);

  const double croppedBounds[6] = { -1.0, 0.0, 0.0, 1.5, -1.0, 1.0 };
  vtkSmartPointer<vtkVolume> cropped =
    PostFXTest::MakeBoxVolume(BoxBounds, Spacing, 1.0, SampleDistance);
  auto* croppedMapper = vtkGPUVolumeRayCastMapper::SafeDownCast(cropped->GetMapper());
  croppedMapper->CroppingOn();
  croppedMapper->SetCroppingRegionPlanes(-2.0, 0.0, -1.0, 2.0, -2.0, 2.0);
  croppedMapper->SetCroppingRegionFlagsToSubVolume();
  Capture croppedMesh, croppedVolume;
  Render(window, renderer, BoxMesh(croppedBounds), croppedMesh);
  Render(window, renderer, cropped, croppedVolume);
  const Comparison crop = Compare(renderer, croppedBounds, floorOnly, croppedMesh, croppedVolume);
  for (const auto& named : { std::make_pair("clipped", &clip), std::make_pair("cropped", &crop) })
  {
    std::printf("%s: %ld box pixels, depth error max %.5f mean %.5f; band %ld px, AO mesh %.4f "
                "volume %.4f, mean |diff| %.4f\n",
      named.first, named.second->BoxPixels, named.second->MaxDepthError,
      named.second->MeanDepthError, named.second->BandPixels, named.second->MeshBand,
      named.second->VolumeBand, named.second->BandDifference);
  }

  bool ok = true;
  ok &= PostFXTest::Check(whole.BoxPixels > 5000, "the box covers the image centre");
  // The crossing is bisected between the two samples that straddle it, so
  // flat faces match to a small fraction of a sample (measured mean 0.0005,
  // 0.05 sample distances). The largest errors sit on the box's edges, which
  // trilinear interpolation of a voxelized box rounds off by up to about half
  // a voxel (measured max 0.030 = 0.6 voxel spacings).
  ok &= PostFXTest::Check(
    whole.MeanDepthError <= 0.1 * SampleDistance, "mean depth error within 0.1 sample");
  ok &= PostFXTest::Check(
    whole.MaxDepthError <= 0.75 * Spacing, "max depth error (edges) within 0.75 voxel");
  ok &= PostFXTest::Check(whole.BandPixels > 1000, "the contact band is visible");
  ok &= PostFXTest::Check(whole.MeshBand > 0.1, "the mesh box darkens the floor next to it");
  // Measured: mean AO 0.1222 (mesh) vs 0.1196 (volume), mean |diff| 0.0034.
  ok &= PostFXTest::Check(whole.BandDifference <= 0.01, "contact darkening matches the mesh box");
  ok &= PostFXTest::Check(clearDepthError == 0.0, "a transparent volume writes no depth");
  ok &= PostFXTest::Check(clearOcclusionError == 0.0, "a transparent volume changes no AO");
  for (const Comparison* cut : { &clip, &crop })
  {
    ok &= PostFXTest::Check(cut->BoxPixels > 2000, "the cut box is visible");
    ok &= PostFXTest::Check(cut->MeanDepthError <= CutMeanDepthBound, "cut box: mean depth error");
    ok &= PostFXTest::Check(cut->MaxDepthError <= CutMaxDepthBound, "cut box: max depth error");
    ok &= PostFXTest::Check(cut->BandDifference <= 0.01, "cut box: contact darkening matches");
  }
  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  return ok ? 0 : 1;
}
