// vtkPostFXVolumeReferenceAO against closed forms: a uniform fog, where the
// first surface's depth and every ray's transmittance are known; an empty
// volume; results that do not depend on the ray count where the answer is exact.
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPostFXVolumeReferenceAO.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
const int Size = 40; // the box is Size units along each axis, spacing 1

vtkSmartPointer<vtkImageData> UniformBox(double value)
{
  vtkNew<vtkImageData> box;
  box->SetDimensions(Size + 1, Size + 1, Size + 1);
  box->AllocateScalars(VTK_FLOAT, 1);
  box->GetPointData()->GetScalars()->Fill(value);
  return box;
}

// Opacity `alpha` per unit distance at every scalar.
vtkSmartPointer<vtkVolumeProperty> ConstantOpacity(double alpha)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-10.0, alpha);
  opacity->AddPoint(10.0, alpha);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.0);
  return property;
}

// Looking down -z at the middle of the box's front face, parallel rays.
vtkSmartPointer<vtkCamera> FrontCamera()
{
  vtkNew<vtkCamera> camera;
  camera->ParallelProjectionOn();
  camera->SetPosition(0.5 * Size, 0.5 * Size, 3.0 * Size);
  camera->SetFocalPoint(0.5 * Size, 0.5 * Size, 0.5 * Size);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(4.0);
  camera->SetClippingRange(1.0, 5.0 * Size);
  return camera;
}

vtkSmartPointer<vtkImageData> Trace(vtkImageData* volume, vtkVolumeProperty* property, int rays)
{
  vtkNew<vtkPostFXVolumeReferenceAO> ao;
  ao->SetInputData(volume);
  ao->SetVolumeProperty(property);
  ao->SetCamera(FrontCamera());
  ao->SetImageSize(16, 16);
  ao->SetRadius(5.0);
  ao->SetRaysPerPixel(rays);
  ao->SetSampleDistance(0.5);
  ao->Update();
  return ao->GetOutput();
}
}

TEST(PostFXVolumeReferenceAO, UniformFogGivesTheClosedForm)
{
  // Accumulated opacity after n steps of 0.5: 1 - 0.95^(0.5 n) >= 0.5 first at
  // n = 28, 13.5 units in: deeper than the radius, so every ray of length 5
  // stays in the fog and transmits 0.95^5 whatever its direction.
  const double expected = 1.0 - std::pow(0.95, 5.0);
  for (int rays : { 1, 16 })
  {
    vtkSmartPointer<vtkImageData> image = Trace(UniformBox(1.0), ConstantOpacity(0.05), rays);
    vtkDataArray* occlusion = image->GetPointData()->GetArray("Occlusion");
    vtkDataArray* covered = image->GetPointData()->GetArray("Covered");
    ASSERT_NE(covered, nullptr);
    for (vtkIdType i = 0; i < occlusion->GetNumberOfTuples(); ++i)
    {
      ASSERT_EQ(covered->GetComponent(i, 0), 1) << "pixel " << i;
      ASSERT_NEAR(occlusion->GetComponent(i, 0), expected, 1e-5) << "pixel " << i << ", " << rays << " rays";
    }
  }
}

TEST(PostFXVolumeReferenceAO, ThinFogNeverReachesTheThreshold)
{
  // 40 units of opacity 0.01 accumulate 1 - 0.99^40 = 0.33 < 0.5: no surface.
  vtkSmartPointer<vtkImageData> image = Trace(UniformBox(1.0), ConstantOpacity(0.01), 4);
  vtkDataArray* covered = image->GetPointData()->GetArray("Covered");
  EXPECT_EQ(covered->GetRange(0)[1], 0.0);
  EXPECT_EQ(image->GetPointData()->GetScalars()->GetRange(0)[1], 0.0);
}

TEST(PostFXVolumeReferenceAO, MissingInputsAreErrorsNotCrashes)
{
  vtkNew<vtkPostFXVolumeReferenceAO> ao;
  ao->SetInputData(UniformBox(1.0));
  int errors = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&errors);
  count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  ao->AddObserver(vtkCommand::ErrorEvent, count);
  ao->Update(); // no camera, no property
  EXPECT_GE(errors, 1);
  EXPECT_EQ(ao->GetOutput()->GetPointData()->GetArray("Covered")->GetRange(0)[1], 0.0);
}
