// Bloom math tests render a known pattern (PostFXTest::PatternPass) through
// the seed bloom and read the window back, or through the mip-chain bloom and
// read the HDR result back from a float capture (BloomPatternHDR).
#ifndef PostFXBloomTest_h
#define PostFXBloomTest_h

#include "PostFXTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include <functional>
#include <vector>

namespace PostFXTest
{
/** Seed-bloom `pattern` in a size x size window; returns the window's pixels. */
inline vtkSmartPointer<vtkImageData> BloomPattern(
  PatternPass* pattern, int size, double tapSpacing, int& glErrors)
{
  vtkNew<vtkRenderer> renderer;
  vtkSmartPointer<vtkRenderWindow> window = MakeWindow(renderer, size, size);
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetMethodToSeed();
  bloom->SetDelegatePass(pattern);
  bloom->SetSeedTapSpacing(tapSpacing);
  renderer->SetPass(bloom);
  window->Render();
  vtkSmartPointer<vtkImageData> pixels = ReadWindow(window);
  glErrors = CountGLErrors(window, "after bloom");
  renderer->SetPass(nullptr);
  bloom->ReleaseGraphicsResources(window);
  return pixels;
}

/**
 * The HDR color a PostFX pass captured in its last frame (RGBA floats, rows
 * from the bottom): its G-buffer's color target read back.
 */
inline std::vector<float> CapturedColor(vtkPostFXEffectPass* pass)
{
  vtkTextureObject* color = pass->GetGBuffer()->GetColorTexture();
  std::vector<float> pixels(static_cast<size_t>(color->GetWidth()) * color->GetHeight() * 4);
  color->Activate();
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, pixels.data());
  color->Deactivate();
  return pixels;
}

/**
 * MipChain-bloom `pattern` (configured by `setup`) in a size x size window and
 * return the HDR result (RGBA floats), captured by an outer PostFX pass whose
 * G-buffer color target is RGBA16F (a seed bloom of strength 0, which always
 * captures and passes its input through unchanged).
 */
inline std::vector<float> BloomPatternHDR(PatternPass* pattern, int size,
  const std::function<void(vtkPostFXBloomPass*)>& setup, int& glErrors,
  vtkPostFXBloomPass* keep = nullptr)
{
  vtkNew<vtkRenderer> renderer;
  vtkSmartPointer<vtkRenderWindow> window = MakeWindow(renderer, size, size);
  vtkSmartPointer<vtkPostFXBloomPass> bloom = keep ? keep : vtkPostFXBloomPass::New();
  if (!keep)
  {
    bloom->UnRegister(nullptr);
  }
  bloom->SetMethodToMipChain();
  bloom->SetDelegatePass(pattern);
  setup(bloom);
  vtkNew<vtkPostFXBloomPass> capture;
  capture->SetMethodToSeed();
  capture->SetStrength(0.0);
  capture->SetDelegatePass(bloom);
  renderer->SetPass(capture);
  window->Render();
  std::vector<float> pixels = CapturedColor(capture);
  bloom->CollectStatistics();
  glErrors = CountGLErrors(window, "after HDR bloom");
  renderer->SetPass(nullptr);
  capture->ReleaseGraphicsResources(window);
  return pixels;
}

/** Channel c of pixel (x, y). */
inline double Pixel(vtkImageData* image, int x, int y, int c)
{
  int dims[3];
  image->GetDimensions(dims);
  return image->GetPointData()->GetScalars()->GetComponent(
    static_cast<vtkIdType>(y) * dims[0] + x, c);
}
}

#endif
