// vtkPostFXSSAOPass::VolumeOcclusionRays against the volume reference:
// 1. On a soft volume (two overlapping fog balls) the screen-space AO misses
//    the semi-transparent material around the surface; the traced volume
//    occlusion must bring the occlusion much closer to
//    vtkPostFXVolumeReferenceAO's Surface estimator (same camera, threshold
//    and sample distance). Measured: RMSE 0.196 screen space (Horizon Low),
//    0.064 traced (8 rays, 8 steps; 0.062 with 64 x 64), 0.101 traced at half
//    resolution (the upsample softens its detail).
// 2. Thickness: a thin opaque rod before a wall. The depth buffer takes the
//    rod to be solid back to the wall and over-darkens the wall beside its
//    shadow (measured: mean bias +0.097 over the rows beside it); traced, the
//    rod subtends what it does (-0.009, 16 rays of 8 steps).
// 3. A mesh quad in front of the volume gets no volume occlusion: its open
//    face stays unoccluded, and the G-buffer's target says "none" (-1) there.
// 4. The target exists only while asked for: 0 rays releases it.
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkPostFXVolumeReferenceAO.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

namespace
{
const int Width = 200, Height = 150;
const int Samples = 49; // per axis, over [-1, 1]
const double Spacing = 2.0 / (Samples - 1);
const double SampleDistance = 0.5 * Spacing;
const double Radius = 0.4;

// A Samples^3 grid over [-1, 1]^3 of field(x, y, z).
vtkSmartPointer<vtkImageData> Grid(const std::function<double(double, double, double)>& field)
{
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(Samples, Samples, Samples);
  grid->SetOrigin(-1.0, -1.0, -1.0);
  grid->SetSpacing(Spacing, Spacing, Spacing);
  grid->AllocateScalars(VTK_FLOAT, 1);
  float* values = static_cast<float*>(grid->GetScalarPointer());
  for (int k = 0; k < Samples; ++k)
    for (int j = 0; j < Samples; ++j)
      for (int i = 0; i < Samples; ++i)
        *values++ =
          static_cast<float>(field(-1.0 + i * Spacing, -1.0 + j * Spacing, -1.0 + k * Spacing));
  return grid;
}

// Two fog balls of density falling off linearly from their centres.
vtkSmartPointer<vtkImageData> FogBalls()
{
  return Grid([](double x, double y, double z) {
    const double a = 1.0 - std::sqrt((x + 0.3) * (x + 0.3) + y * y + z * z) / 0.6;
    const double b = 1.0 - std::sqrt((x - 0.35) * (x - 0.35) + (y - 0.2) * (y - 0.2) + z * z) / 0.5;
    return std::max({ a, b, 0.0 });
  });
}

// Soft: opacity grows slowly with the density (per unit of world distance).
vtkSmartPointer<vtkVolumeProperty> SoftProperty()
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(1.0, 0.5);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.8, 0.8, 0.8);
  color->AddRGBPoint(1.0, 0.8, 0.8, 0.8);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(Spacing);
  property->SetInterpolationTypeToLinear();
  return property;
}

struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkPostFXSSAOPass> AO;
  vtkSmartPointer<vtkImageData> Field = FogBalls();
  vtkSmartPointer<vtkVolumeProperty> Property = SoftProperty();

  Scene()
  {
    vtkNew<vtkGPUVolumeRayCastMapper> mapper;
    mapper->SetInputData(this->Field);
    mapper->AutoAdjustSampleDistancesOff();
    mapper->SetSampleDistance(SampleDistance);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(this->Property);
    this->Renderer->AddViewProp(volume);
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.4, 0.8, 3.2);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0, 1, 0);
    camera->SetClippingRange(0.5, 10.0);
    this->Window = PostFXTest::MakeWindow(this->Renderer, Width, Height);
    this->AO->SetDelegatePass(this->Steps);
    this->AO->SetMethod(vtkPostFXSSAOPass::Horizon);
    this->AO->SetQuality(vtkPostFXSSAOPass::Low);
    this->AO->SetRadius(Radius);
    this->Renderer->SetPass(this->AO);
  }
  ~Scene()
  {
    this->Renderer->SetPass(nullptr);
    this->AO->ReleaseGraphicsResources(this->Window);
  }
};

// RMSE of `occlusion` against the reference where it covers.
double RMSE(vtkImageData* occlusion, vtkImageData* reference)
{
  vtkNew<vtkImageData> covered;
  covered->ShallowCopy(reference);
  covered->GetPointData()->SetScalars(reference->GetPointData()->GetArray("Covered"));
  return PostFXTest::MaskedRMSE(occlusion, reference, covered);
}

bool TracedOcclusionMatchesTheReference()
{
  Scene scene;
  vtkNew<vtkPostFXVolumeReferenceAO> reference;
  reference->SetInputData(scene.Field);
  reference->SetVolumeProperty(scene.Property);
  reference->SetCamera(scene.Renderer->GetActiveCamera());
  reference->SetImageSize(Width, Height);
  reference->SetRadius(Radius);
  reference->SetRaysPerPixel(64);
  reference->SetSampleDistance(SampleDistance);
  reference->SetOpacityThreshold(scene.AO->GetVolumeOpacityThreshold());
  reference->Update();
  vtkImageData* expected = reference->GetOutput();
  const double covered = expected->GetPointData()->GetArray("Covered")->GetRange(0)[1];

  scene.Window->Render();
  const double screenSpace = RMSE(PostFXTest::Occlusion(scene.AO), expected);
  scene.AO->SetVolumeOcclusionRays(8);
  scene.Window->Render();
  const double traced = RMSE(PostFXTest::Occlusion(scene.AO), expected);
  scene.AO->HalfResolutionOn(); // traced at every pixel, taken at each 2x2 block's corner
  scene.Window->Render();
  const double half = RMSE(PostFXTest::Occlusion(scene.AO), expected);
  std::printf("RMSE against the volume reference: screen space %.4f, with volume occlusion %.4f "
              "(%.4f at half resolution)\n",
    screenSpace, traced, half);
  return PostFXTest::Check(covered > 0, "the reference sees the volume") &&
    PostFXTest::Check(traced < 0.5 * screenSpace, "volume occlusion halves the error at least") &&
    PostFXTest::Check(traced < 0.09, "volume occlusion within 0.09 RMSE of the reference") &&
    PostFXTest::Check(half < 0.75 * screenSpace, "and at half resolution, still well below");
}

// A thin opaque rod 0.3 in front of an opaque wall, seen head-on: the wall
// around the rod's shadow is open in the reference (the rod subtends little),
// while a depth buffer takes the rod to be solid all the way back to the wall.
vtkSmartPointer<vtkImageData> RodBeforeWall()
{
  return Grid([](double, double y, double z) {
    const bool wall = z < -0.4;
    const bool rod = std::sqrt(y * y + (z + 0.1) * (z + 0.1)) < 0.06;
    return wall || rod ? 1.0 : 0.0;
  });
}

// Mean occlusion - reference (the bias; each pixel's noise averages out)
// over the wall rows just above the rod's shadow (4 to 12 rows above the
// middle), away from the image's sides.
double BiasBesideTheRod(vtkImageData* occlusion, vtkImageData* reference)
{
  vtkDataArray* expected = reference->GetPointData()->GetArray("Occlusion");
  vtkDataArray* got = occlusion->GetPointData()->GetScalars();
  double sum = 0.0;
  int n = 0;
  for (int y = Height / 2 + 4; y < Height / 2 + 12; ++y)
  {
    for (int x = 40; x < Width - 40; ++x, ++n)
    {
      sum += got->GetComponent(y * Width + x, 0) - expected->GetComponent(y * Width + x, 0);
    }
  }
  return sum / n;
}

bool ThinRodOccludesLessThanTheDepthBufferSays()
{
  Scene scene;
  vtkNew<vtkPiecewiseFunction> opacity; // hard: a step at 0.5
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.45, 0.0);
  opacity->AddPoint(0.55, 1.0);
  scene.Property->SetScalarOpacity(opacity);
  scene.Field = RodBeforeWall();
  auto* volume = vtkVolume::SafeDownCast(scene.Renderer->GetViewProps()->GetItemAsObject(0));
  vtkGPUVolumeRayCastMapper::SafeDownCast(volume->GetMapper())->SetInputData(scene.Field);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 3.2);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  vtkNew<vtkPostFXVolumeReferenceAO> reference;
  reference->SetInputData(scene.Field);
  reference->SetVolumeProperty(scene.Property);
  reference->SetCamera(camera);
  reference->SetImageSize(Width, Height);
  reference->SetRadius(Radius);
  reference->SetRaysPerPixel(64);
  reference->SetSampleDistance(SampleDistance);
  reference->Update();
  scene.Window->Render();
  const double screenSpace =
    BiasBesideTheRod(PostFXTest::Occlusion(scene.AO), reference->GetOutput());
  scene.AO->SetVolumeOcclusionRays(16);
  scene.Window->Render();
  const double traced = BiasBesideTheRod(PostFXTest::Occlusion(scene.AO), reference->GetOutput());
  std::printf("beside a rod before a wall, mean bias against the volume reference: "
              "screen space %.4f, with volume occlusion %.4f\n",
    screenSpace, traced);
  return PostFXTest::Check(screenSpace > 0.05, "the depth buffer over-darkens beside the rod") &&
    PostFXTest::Check(std::fabs(traced) < 0.3 * screenSpace, "the rod is not taken for a solid") &&
    PostFXTest::Check(
      std::fabs(traced) < 0.03, "the wall beside the rod within 0.03 of the reference");
}

bool MeshInFrontGetsNoVolumeOcclusion()
{
  Scene scene;
  // A quad between the camera and the volume, facing the camera, over the
  // lower left of the view.
  const double origin[3] = { -1.2, -1.0, 1.3 }, p1[3] = { -0.2, -1.0, 1.3 },
               p2[3] = { -1.2, -0.2, 1.3 };
  scene.Renderer->AddActor(PostFXTest::MakePlane(origin, p1, p2));
  scene.AO->SetVolumeOcclusionRays(8);
  scene.Window->Render();
  vtkSmartPointer<vtkImageData> occlusion = PostFXTest::Occlusion(scene.AO);
  vtkTextureObject* target = scene.AO->GetGBuffer()->GetVolumeOcclusionTexture();
  if (!PostFXTest::Check(target != nullptr, "the volume-occlusion target is captured"))
  {
    return false;
  }
  vtkNew<vtkImageData> depth;
  scene.AO->GetGBuffer()->ReadViewDepth(depth);
  std::vector<float> traced(static_cast<size_t>(Width) * Height);
  target->Activate();
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, traced.data());
  target->Deactivate();
  // Pixels that see the quad (view depth about 2.3): nearer than any of the
  // volume (2.7 and more).
  long quadPixels = 0, volumePixels = 0;
  double largestOnQuad = 0.0;
  float largestTargetOnQuad = -1e30f;
  for (vtkIdType i = 0; i < Width * Height; ++i)
  {
    const double d = depth->GetPointData()->GetScalars()->GetComponent(i, 0);
    const int x = static_cast<int>(i % Width), y = static_cast<int>(i / Width);
    if (d > 0 && d < 2.5 && x > 2 && y > 2)
    {
      ++quadPixels;
      largestOnQuad =
        std::max(largestOnQuad, occlusion->GetPointData()->GetScalars()->GetComponent(i, 0));
      largestTargetOnQuad = std::max(largestTargetOnQuad, traced[i]);
    }
    volumePixels += d > 2.5 && traced[i] > 0.f;
  }
  std::printf("quad: %ld pixels, largest occlusion %.4f, largest target value %.1f; "
              "%ld volume pixels traced\n",
    quadPixels, largestOnQuad, largestTargetOnQuad, volumePixels);
  return PostFXTest::Check(quadPixels > 300, "the quad covers part of the view") &&
    PostFXTest::Check(volumePixels > 500, "the volume is traced where it is seen") &&
    PostFXTest::Check(largestTargetOnQuad == -1.f, "the quad's pixels hold no volume occlusion") &&
    PostFXTest::Check(largestOnQuad < 0.05, "the quad's open face stays unoccluded");
}

bool TargetOnlyWhileAskedFor()
{
  Scene scene;
  scene.Window->Render();
  const bool none = scene.AO->GetGBuffer()->GetVolumeOcclusionTexture() == nullptr;
  scene.AO->SetVolumeOcclusionRays(4);
  scene.Window->Render();
  const bool some = scene.AO->GetGBuffer()->GetVolumeOcclusionTexture() != nullptr &&
    std::strstr(vtkPostFXGBufferPass::GetInputsAsString(scene.AO->GetGBuffer()->GetInputs()),
      "VolumeOcclusion") != nullptr;
  scene.AO->SetVolumeOcclusionRays(0);
  scene.Window->Render();
  const bool released = scene.AO->GetGBuffer()->GetVolumeOcclusionTexture() == nullptr;
  return PostFXTest::Check(none, "no target by default") &&
    PostFXTest::Check(some, "a target with VolumeOcclusionRays") &&
    PostFXTest::Check(released, "released at 0 rays") &&
    PostFXTest::Check(
      PostFXTest::CountGLErrors(scene.Window, "volume occlusion") == 0, "no GL errors");
}
}

int TestVolumeOcclusion(int, char*[])
{
  bool ok = TracedOcclusionMatchesTheReference();
  ok = ThinRodOccludesLessThanTheDepthBufferSays() && ok;
  ok = MeshInFrontGetsNoVolumeOcclusion() && ok;
  ok = TargetOnlyWhileAskedFor() && ok;
  return ok ? 0 : 1;
}
