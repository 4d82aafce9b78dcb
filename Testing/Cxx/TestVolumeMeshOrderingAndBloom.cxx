// Volumes and meshes together under PostFX:
// 1. Visibility is VTK's own: a mesh sphere in front of an opaque box volume,
//    a sphere half inside it and a semi-transparent slab in front of both look
//    the same through the SSAO pass (at intensity 0) as without PostFX.
// 2. Occlusion flows both ways: the sphere darkens the volume's face next to
//    it, and the volume darkens the sphere where they meet.
// 3. Bloom works on volume color: a volume whose color is scaled past 1 (the
//    mapper's FinalColorWindow) glows into its surroundings, far more than
//    the same volume within [0, 1] (which the soft knee passes only a little).
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
const int Width = 320, Height = 240;
const double BoxBounds[6] = { -1.0, 1.0, -1.0, 1.0, -1.0, 1.0 };

vtkSmartPointer<vtkActor> Sphere(double x, double y, double z, double radius)
{
  vtkNew<vtkSphereSource> source;
  source->SetCenter(x, y, z);
  source->SetRadius(radius);
  source->SetThetaResolution(48);
  source->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  return actor.Get();
}

void FrontCamera(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(1.5, 3.5, 6.0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetClippingRange(1.0, 20.0);
}

struct Frame
{
  vtkSmartPointer<vtkImageData> Color;
  vtkNew<vtkImageData> Occlusion;
  vtkNew<vtkImageData> ViewDepth;
};

// Render the renderer's props through `pass` (nullptr: VTK's own render
// steps) and read what the user sees, plus AO and view depth when SSAO ran.
void Render(vtkRenderWindow* window, vtkRenderer* renderer, vtkRenderPass* pass, Frame& out)
{
  vtkNew<vtkRenderStepsPass> steps;
  renderer->SetPass(pass ? pass : steps.Get());
  window->Render();
  out.Color = PostFXTest::ReadWindow(window);
  if (auto* ao = vtkPostFXSSAOPass::SafeDownCast(pass))
  {
    ao->ReadOcclusion(out.Occlusion);
    ao->GetGBuffer()->ReadViewDepth(out.ViewDepth);
  }
  renderer->SetPass(nullptr);
  if (pass)
  {
    pass->ReleaseGraphicsResources(window);
  }
}

float At(vtkImageData* image, int x, int y, int component = 0)
{
  const int components = image->GetNumberOfScalarComponents();
  return static_cast<float*>(image->GetScalarPointer())[(y * Width + x) * components + component];
}

vtkSmartPointer<vtkPostFXSSAOPass> HorizonAO(double intensity)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetMethod(vtkPostFXSSAOPass::Horizon);
  ao->SetRadius(0.4);
  ao->SetIntensity(intensity);
  ao->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
  return ao.Get();
}

// 1 and 2 on one scene.
bool CheckOrderingAndTwoWayOcclusion(vtkRenderWindow* window)
{
  vtkNew<vtkRenderer> renderer;
  FrontCamera(renderer);
  window->AddRenderer(renderer);
  vtkSmartPointer<vtkVolume> box = PostFXTest::MakeBoxVolume(BoxBounds, 0.05, 1.0, 0.01);
  vtkSmartPointer<vtkVolume> slab = PostFXTest::MakeBoxVolume(
    std::vector<double>{ -1.6, -0.9, -1.2, 1.2, 1.1, 1.6 }.data(), 0.05, 0.4, 0.01);
  vtkSmartPointer<vtkActor> front = Sphere(0.0, 0.0, 1.45, 0.5);  // touches the face z = 1
  vtkSmartPointer<vtkActor> onTop = Sphere(-0.2, 1.45, 0.0, 0.5); // rests on the face y = 1
  vtkSmartPointer<vtkActor> inside = Sphere(1.0, 0.6, 0.3, 0.45); // half inside the box

  bool ok = true;
  // 1. Same picture as VTK without PostFX (AO computed, applied at intensity 0).
  renderer->AddVolume(box);
  renderer->AddVolume(slab);
  renderer->AddActor(front);
  renderer->AddActor(inside);
  Frame plain, unshaded;
  Render(window, renderer, nullptr, plain);
  Render(window, renderer, HorizonAO(0.0), unshaded);
  double maxColorDifference = 0.0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        maxColorDifference = std::max(maxColorDifference,
          static_cast<double>(std::fabs(At(plain.Color, x, y, c) - At(unshaded.Color, x, y, c))));
      }
    }
  }
  std::printf("max color difference to VTK without PostFX: %.4f (x 255 = %.2f)\n",
    maxColorDifference, 255 * maxColorDifference);
  // One 8-bit step: the scene color passes a 16-bit float target on the way.
  ok &= PostFXTest::Check(maxColorDifference <= 1.0 / 255 + 1e-6, "visibility as without PostFX");

  // 2. Occlusion both ways: AO of the pair minus AO of each alone.
  renderer->RemoveAllViewProps();
  renderer->AddVolume(box);
  Frame volumeAlone;
  Render(window, renderer, HorizonAO(1.0), volumeAlone);
  renderer->RemoveAllViewProps();
  renderer->AddActor(onTop);
  Frame sphereAlone;
  Render(window, renderer, HorizonAO(1.0), sphereAlone);
  renderer->AddVolume(box);
  Frame together;
  Render(window, renderer, HorizonAO(1.0), together);

  double onVolume = 0.0, onSphere = 0.0;
  long volumePixels = 0, spherePixels = 0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const float depth = At(together.ViewDepth, x, y);
      const float gain = At(together.Occlusion, x, y) -
        std::max(At(volumeAlone.Occlusion, x, y), At(sphereAlone.Occlusion, x, y));
      if (depth > 0.f && std::fabs(depth - At(volumeAlone.ViewDepth, x, y)) < 1e-3f)
      {
        onVolume = std::max(onVolume, static_cast<double>(gain)); // the volume's face
        ++volumePixels;
      }
      else if (depth > 0.f && std::fabs(depth - At(sphereAlone.ViewDepth, x, y)) < 1e-3f)
      {
        onSphere = std::max(onSphere, static_cast<double>(gain)); // the sphere
        ++spherePixels;
      }
    }
  }
  std::printf("occlusion added by the other object: on the volume %.3f (%ld px), on the sphere "
              "%.3f (%ld px)\n",
    onVolume, volumePixels, onSphere, spherePixels);
  ok &= PostFXTest::Check(onVolume > 0.2, "the mesh darkens the volume next to it");
  ok &= PostFXTest::Check(onSphere > 0.2, "the volume darkens the mesh next to it");
  window->RemoveRenderer(renderer);
  return ok;
}

// 3. Light that bloom adds to the background, for a box volume of `brightness`.
double BloomAddedLight(vtkRenderWindow* window, double brightness)
{
  vtkNew<vtkRenderer> renderer;
  FrontCamera(renderer);
  window->AddRenderer(renderer);
  vtkSmartPointer<vtkVolume> box = PostFXTest::MakeBoxVolume(BoxBounds, 0.05, 1.0, 0.01);
  auto* mapper = vtkGPUVolumeRayCastMapper::SafeDownCast(box->GetMapper());
  mapper->SetFinalColorWindow(1.0 / brightness); // color scale = brightness
  mapper->SetFinalColorLevel(0.5 / brightness);  // bias 0
  renderer->AddVolume(box);
  Frame without, with;
  Render(window, renderer, nullptr, without);
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
  Render(window, renderer, bloom, with);
  double added = 0.0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      added += At(with.Color, x, y, 0) - At(without.Color, x, y, 0);
    }
  }
  window->RemoveRenderer(renderer);
  return added / (Width * Height);
}
}

int TestVolumeMeshOrderingAndBloom(int, char*[])
{
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(nullptr, Width, Height);
  bool ok = CheckOrderingAndTwoWayOcclusion(window);
  const double dim = BloomAddedLight(window, 1.0), bright = BloomAddedLight(window, 4.0);
  std::printf("mean red added by bloom: volume color x1 %.5f, x4 %.5f\n", dim, bright);
  // Measured: x1 0.0005, x4 0.032 (mean over the whole image).
  ok &= PostFXTest::Check(bright > 0.015, "a volume brighter than 1 blooms");
  ok &= PostFXTest::Check(bright > 4.0 * dim, "the glow comes from the color above 1");
  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  return ok ? 0 : 1;
}
