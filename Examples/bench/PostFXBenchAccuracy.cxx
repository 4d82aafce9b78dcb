#include "PostFXBenchAccuracy.h"

#include "PostFXImageWriter.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXReferenceAO.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>

//------------------------------------------------------------------------------
vtkSmartPointer<vtkFloatArray> PostFXBench::ReadColor(vtkRenderWindow* window)
{
  vtkNew<vtkFloatArray> pixels;
  const int* size = window->GetSize();
  window->GetRGBAPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  return pixels;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> PostFXBench::ScalarImage(int width, int height, vtkDataArray* values)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(values);
  return image;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkFloatArray> PostFXBench::OcclusionFromRatio(
  vtkFloatArray* composite, vtkFloatArray* plain)
{
  vtkNew<vtkFloatArray> occlusion;
  const vtkIdType n = plain->GetNumberOfTuples();
  occlusion->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double ratio = 0.0;
    int channels = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double p = plain->GetComponent(i, c);
      if (p > 0.02)
      {
        ratio += composite->GetComponent(i, c) / p;
        ++channels;
      }
    }
    occlusion->SetValue(
      i, channels ? static_cast<float>(1.0 - std::min(1.0, ratio / channels)) : 0.f);
  }
  return occlusion;
}

//------------------------------------------------------------------------------
PostFXBench::Comparison PostFXBench::Compare(
  vtkRenderWindow* window, Scene& scene, vtkRenderPass* steps, const Settings& settings, int rays)
{
  const int w = settings.ErrorWidth, h = settings.ErrorHeight;
  scene.Renderer->SetPass(steps);
  window->Render(); // sets up camera clipping range as the GPU sees it
  Comparison c;
  c.Plain = ReadColor(window);

  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkPostFXReferenceAO> reference;
  reference->SetRenderer(scene.Renderer);
  reference->SetImageSize(w, h);
  reference->SetRadius(scene.Radius);
  reference->SetRaysPerPixel(rays);
  reference->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "  reference " << w << "x" << h << " x " << rays << " rays: " << std::fixed
            << std::setprecision(1) << seconds << " s\n";
  vtkImageData* referenceImage = reference->GetOutput();
  if (settings.Images)
  {
    vtkNew<vtkFloatArray> values;
    values->DeepCopy(referenceImage->GetPointData()->GetArray("Occlusion"));
    std::string imageError;
    PostFXDemo::WriteGrayImage(values->GetPointer(0), w, h, true,
      settings.Output + "/ao-" + scene.Name + "-reference.png", imageError);
  }
  vtkDataArray* covered = referenceImage->GetPointData()->GetArray("Covered");

  // Compared pixels: covered by the reference and lit in the plain render
  // (vtkSSAOPass's AO is only readable where there is light to darken).
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetNumberOfTuples(w * h);
  for (vtkIdType i = 0; i < w * h; ++i)
  {
    const double luminance =
      c.Plain->GetComponent(i, 0) + c.Plain->GetComponent(i, 1) + c.Plain->GetComponent(i, 2);
    mask->SetValue(i, covered && covered->GetComponent(i, 0) > 0 && luminance > 0.06 ? 1 : 0);
  }
  c.Mask = ScalarImage(w, h, mask);
  c.Reference = ScalarImage(w, h, referenceImage->GetPointData()->GetArray("Occlusion"));
  return c;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPostFXImageError> PostFXBench::ErrorOf(
  vtkImageData* occlusion, const Comparison& c)
{
  vtkNew<vtkPostFXImageError> error;
  error->SetInputData(occlusion);
  error->SetReferenceData(c.Reference);
  error->SetMaskData(c.Mask);
  error->Update();
  return error.Get();
}
