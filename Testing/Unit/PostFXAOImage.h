// The reference AO filters' output as plain arrays, which the unit tests index by pixel.
#ifndef PostFXAOImage_h
#define PostFXAOImage_h

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

namespace PostFXUnit
{
struct AOImage
{
  int Width = 0;
  int Height = 0;
  std::vector<float> Occlusion;
  std::vector<unsigned char> Covered;
  float AO(int i, int j) const { return this->Occlusion[static_cast<size_t>(j) * this->Width + i]; }
  bool IsCovered(int i, int j) const
  {
    return this->Covered[static_cast<size_t>(j) * this->Width + i] != 0;
  }
};

// A missing array is a test failure, not a crash: the image is then left empty.
inline AOImage ReadAOImage(vtkImageData* output)
{
  AOImage image;
  int dims[3];
  output->GetDimensions(dims);
  image.Width = dims[0];
  image.Height = dims[1];
  auto* occlusion = vtkFloatArray::SafeDownCast(output->GetPointData()->GetArray("Occlusion"));
  auto* covered = vtkUnsignedCharArray::SafeDownCast(output->GetPointData()->GetArray("Covered"));
  EXPECT_NE(occlusion, nullptr);
  EXPECT_NE(covered, nullptr);
  if (occlusion && covered)
  {
    image.Occlusion.assign(occlusion->GetPointer(0), occlusion->GetPointer(0) + dims[0] * dims[1]);
    image.Covered.assign(covered->GetPointer(0), covered->GetPointer(0) + dims[0] * dims[1]);
  }
  return image;
}
}

#endif
