#include "PostFXBenchAccuracy.h"

#include "PostFXImageWriter.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXReferenceAO.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkPostFXScreenSpaceReferenceAO.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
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
  c.Width = w;
  c.Height = h;

  // Smooth pixels: the whole 7x7 window compared, and the blurred reference
  // within SmoothRange over it.
  std::vector<double> referenceAO(static_cast<size_t>(w) * h);
  for (vtkIdType i = 0; i < w * h; ++i)
  {
    referenceAO[i] = c.Reference->GetPointData()->GetScalars()->GetComponent(i, 0);
  }
  const std::vector<double> blurred = Gaussian7x7(referenceAO, w, h);
  c.Smooth.assign(static_cast<size_t>(w) * h, 0);
  for (int y = 3; y < h - 3; ++y)
  {
    for (int x = 3; x < w - 3; ++x)
    {
      bool inside = true;
      double lo = 1e30, hi = -1e30;
      for (int dy = -3; dy <= 3 && inside; ++dy)
      {
        for (int dx = -3; dx <= 3; ++dx)
        {
          const vtkIdType k = static_cast<vtkIdType>(y + dy) * w + x + dx;
          inside = inside && mask->GetValue(k) != 0;
          lo = std::min(lo, blurred[k]);
          hi = std::max(hi, blurred[k]);
        }
      }
      c.Smooth[static_cast<size_t>(y) * w + x] = inside && hi - lo <= SmoothRange ? 1 : 0;
    }
  }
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

//------------------------------------------------------------------------------
std::vector<double> PostFXBench::Gaussian7x7(
  const std::vector<double>& image, int width, int height)
{
  double weights[7];
  double sum = 0.0;
  for (int k = -3; k <= 3; ++k)
  {
    weights[k + 3] = std::exp(-0.5 * k * k / (1.5 * 1.5));
    sum += weights[k + 3];
  }
  for (double& weight : weights)
  {
    weight /= sum;
  }
  // Separable: along x, then along y.
  std::vector<double> along(image), blurred(image);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 3; x < width - 3; ++x)
    {
      double v = 0.0;
      for (int k = -3; k <= 3; ++k)
      {
        v += weights[k + 3] * image[static_cast<size_t>(y) * width + x + k];
      }
      along[static_cast<size_t>(y) * width + x] = v;
    }
  }
  for (int y = 3; y < height - 3; ++y)
  {
    for (int x = 3; x < width - 3; ++x)
    {
      double v = 0.0;
      for (int k = -3; k <= 3; ++k)
      {
        v += weights[k + 3] * along[static_cast<size_t>(y + k) * width + x];
      }
      blurred[static_cast<size_t>(y) * width + x] = v;
    }
  }
  return blurred;
}

//------------------------------------------------------------------------------
double PostFXBench::NoiseRMS(vtkImageData* occlusion, const Comparison& c)
{
  vtkDataArray* values = occlusion ? occlusion->GetPointData()->GetScalars() : nullptr;
  const vtkIdType n = static_cast<vtkIdType>(c.Width) * c.Height;
  if (!values || values->GetNumberOfTuples() != n)
  {
    return NaN;
  }
  std::vector<double> ao(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    ao[i] = values->GetComponent(i, 0);
  }
  const std::vector<double> blurred = Gaussian7x7(ao, c.Width, c.Height);
  double sum = 0.0;
  long count = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (c.Smooth[i])
    {
      sum += (ao[i] - blurred[i]) * (ao[i] - blurred[i]);
      ++count;
    }
  }
  return count ? std::sqrt(sum / count) : NaN;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> PostFXBench::ScreenSpaceLimit(
  vtkRenderWindow* window, Scene& scene, vtkRenderPass* steps, int rays, double thickness,
  int layers)
{
  // Any AO method that reads normals captures both targets.
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetMethodToHorizon();
  ao->SetSecondDepthLayer(layers == 2);
  ao->SetRadius(scene.Radius);
  ao->SetDelegatePass(steps);
  scene.Renderer->SetPass(ao);
  window->Render();
  vtkPostFXGBufferPass* gbuffer = ao->GetGBuffer();
  vtkNew<vtkImageData> input;
  auto result = vtkSmartPointer<vtkImageData>::New();
  vtkTextureObject* normalTexture = gbuffer->GetNormalTexture();
  if (gbuffer->ReadViewDepth(input) && normalTexture)
  {
    int dims[3];
    input->GetDimensions(dims);
    input->GetPointData()->GetScalars()->SetName("ViewDepth");
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1]);
    window->MakeCurrent();
    normalTexture->Activate();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_FLOAT, normals->GetPointer(0));
    normalTexture->Deactivate();
    input->GetPointData()->AddArray(normals);
    if (layers == 2 && !gbuffer->ReadSecondViewDepth(input))
    {
      std::cerr << "  no second depth layer: the limit is the single layer's\n";
    }

    vtkNew<vtkPostFXScreenSpaceReferenceAO> oracle;
    oracle->SetInputData(input);
    oracle->SetCamera(scene.Renderer->GetActiveCamera());
    oracle->SetRadius(scene.Radius);
    oracle->SetRaysPerPixel(rays);
    oracle->SetThickness(thickness * scene.Radius);
    const auto start = std::chrono::steady_clock::now();
    oracle->Update();
    std::cout << "  screen-space limit " << dims[0] << "x" << dims[1] << " x " << rays
              << " rays: " << std::fixed << std::setprecision(1)
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
              << " s\n";
    result->DeepCopy(oracle->GetOutput());
  }
  scene.Renderer->SetPass(nullptr);
  ao->ReleaseGraphicsResources(window);
  return result;
}
