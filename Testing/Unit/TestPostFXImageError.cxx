// vtkPostFXImageError against values computed by hand on tiny images.
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXImageError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>

namespace
{
vtkSmartPointer<vtkImageData> Image(int width, int height, std::initializer_list<float> values)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfTuples(width * height);
  vtkIdType i = 0;
  for (float v : values)
  {
    scalars->SetValue(i++, v);
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}
}

TEST(PostFXImageError, HandComputedMetricsOnFourPixels)
{
  // Differences 0, 0.1, -0.2, 0.4: squares sum to 0.21.
  auto test = Image(2, 2, { 0.5f, 0.6f, 0.3f, 0.9f });
  auto reference = Image(2, 2, { 0.5f, 0.5f, 0.5f, 0.5f });
  vtkNew<vtkPostFXImageError> error;
  error->SetInputData(test);
  error->SetReferenceData(reference);
  error->Update();
  EXPECT_EQ(error->GetNumberOfComparedPixels(), 4);
  EXPECT_NEAR(error->GetRMSE(), std::sqrt(0.21 / 4), 1e-6);
  EXPECT_NEAR(error->GetMeanAbsoluteError(), 0.7 / 4, 1e-6);
  EXPECT_NEAR(error->GetMaxError(), 0.4, 1e-6);
  EXPECT_NEAR(error->GetPSNR(), 20 * std::log10(1.0 / std::sqrt(0.21 / 4)), 1e-4);
  // The output is the absolute difference.
  vtkImageData* difference = error->GetOutput();
  EXPECT_NEAR(difference->GetPointData()->GetScalars()->GetComponent(3, 0), 0.4, 1e-6);
}

TEST(PostFXImageError, MaskSelectsThePixelsCompared)
{
  auto test = Image(2, 2, { 0.5f, 0.6f, 0.3f, 0.9f });
  auto reference = Image(2, 2, { 0.5f, 0.5f, 0.5f, 0.5f });
  auto mask = Image(2, 2, { 1.f, 1.f, 0.f, 0.f }); // only the first two pixels
  vtkNew<vtkPostFXImageError> error;
  error->SetInputData(test);
  error->SetReferenceData(reference);
  error->SetMaskData(mask);
  error->Update();
  EXPECT_EQ(error->GetNumberOfComparedPixels(), 2);
  EXPECT_NEAR(error->GetRMSE(), std::sqrt(0.01 / 2), 1e-6);
  EXPECT_NEAR(error->GetMeanAbsoluteError(), 0.05, 1e-6);
  EXPECT_NEAR(error->GetMaxError(), 0.1, 1e-6);
}

TEST(PostFXImageError, IdenticalImagesAreAPerfectMatch)
{
  auto a = Image(3, 1, { 0.1f, 0.7f, 0.2f });
  vtkNew<vtkPostFXImageError> error;
  error->SetInputData(a);
  error->SetReferenceData(a);
  error->Update();
  EXPECT_EQ(error->GetRMSE(), 0.0);
  EXPECT_EQ(error->GetPSNR(), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(error->GetSSIM(), 1.0, 1e-12);
}

TEST(PostFXImageError, SSIMByHandOnOneWindow)
{
  // 2x1 images are one 7x7 window for both pixels (the window is clipped):
  // a = (0, 1), b = (0, 0.5): means 0.5 and 0.25, variances 0.25 and 0.0625,
  // covariance 0.125; C1 = 1e-4, C2 = 9e-4.
  auto a = Image(2, 1, { 0.f, 1.f });
  auto b = Image(2, 1, { 0.f, 0.5f });
  vtkNew<vtkPostFXImageError> error;
  error->SetInputData(a);
  error->SetReferenceData(b);
  error->Update();
  const double c1 = 1e-4, c2 = 9e-4;
  const double expected =
    ((2 * 0.5 * 0.25 + c1) * (2 * 0.125 + c2)) / ((0.25 + 0.0625 + c1) * (0.25 + 0.0625 + c2));
  EXPECT_NEAR(error->GetSSIM(), expected, 1e-9);
}

TEST(PostFXImageError, MismatchedSizesFail)
{
  auto a = Image(2, 1, { 0.f, 1.f });
  auto b = Image(1, 1, { 0.f });
  vtkNew<vtkPostFXImageError> error;
  error->SetInputData(a);
  error->SetReferenceData(b);
  error->GlobalWarningDisplayOff();
  EXPECT_EQ(error->GetExecutive()->Update(), 0);
}
