// Bloom math tests render a known pattern (PostFXTest::PatternPass) through
// the seed bloom and read the window back.
#ifndef PostFXBloomTest_h
#define PostFXBloomTest_h

#include "PostFXTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

namespace PostFXTest
{
/** Bloom `pattern` in a size x size window; returns the window's pixels. */
inline vtkSmartPointer<vtkImageData> BloomPattern(
  PatternPass* pattern, int size, double tapSpacing, int& glErrors)
{
  vtkNew<vtkRenderer> renderer;
  vtkSmartPointer<vtkRenderWindow> window = MakeWindow(renderer, size, size);
  vtkNew<vtkPostFXBloomPass> bloom;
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

/** Channel c of pixel (x, y). */
inline double Pixel(vtkImageData* image, int x, int y, int c)
{
  int dims[3];
  image->GetDimensions(dims);
  return image->GetPointData()->GetScalars()->GetComponent(static_cast<vtkIdType>(y) * dims[0] + x, c);
}
}

#endif
