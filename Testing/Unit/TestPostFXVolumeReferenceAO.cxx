// vtkPostFXVolumeReferenceAO against closed forms: a uniform fog, where the
// first surface's depth and every ray's transmittance are known; a fog slab
// over an opaque floor (the transmittance integrated over the hemisphere by
// quadrature); a sphere floating over a floor (its cosine-weighted solid angle,
// for both estimators); a sharp surface between steps; an empty volume.
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPostFXVolumeReferenceAO.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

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

// A box of dims[0] x dims[1] x dims[2] samples, spacing 1, from a field of (x, y, z).
vtkSmartPointer<vtkImageData> Box(
  const int dims[3], const std::function<double(double, double, double)>& field)
{
  vtkNew<vtkImageData> box;
  box->SetDimensions(dims[0], dims[1], dims[2]);
  box->AllocateScalars(VTK_FLOAT, 1);
  vtkDataArray* scalars = box->GetPointData()->GetScalars();
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        scalars->SetComponent(
          (static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i, 0, field(i, j, k));
  return box;
}

// Parallel rays straight down -z onto (x, y), `halfHeight` units each side.
vtkSmartPointer<vtkCamera> DownCamera(double x, double y, double top, double halfHeight)
{
  vtkNew<vtkCamera> camera;
  camera->ParallelProjectionOn();
  camera->SetPosition(x, y, top + 10.0);
  camera->SetFocalPoint(x, y, 0.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(halfHeight);
  camera->SetClippingRange(1.0, top + 20.0);
  return camera;
}

double Mean(vtkDataArray* values)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    sum += values->GetComponent(i, 0);
  }
  return sum / values->GetNumberOfTuples();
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
      ASSERT_NEAR(occlusion->GetComponent(i, 0), expected, 1e-5)
        << "pixel " << i << ", " << rays << " rays";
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

namespace
{
// Per-pixel AO of a floor point under an opaque sphere (centre `height` above
// the floor, radius r) at horizontal distance rho: the sphere's cosine-weighted
// solid angle, height r^2 / D^3, D the distance to its centre.
double SphereOverFloor(double rho, double height, double r)
{
  const double d = std::sqrt(rho * rho + height * height);
  return height * r * r / (d * d * d);
}

// Sphere of radius 5 centred 10 above a floor at z = 4, in a 40-unit box:
// opaque where the field max(4 - z, 5 - |x - c|) is positive.
struct FloatingSphere
{
  static constexpr double Floor = 4.0, Height = 10.0, R = 5.0, Centre = 20.0;
  static constexpr int Pixels = 24;
  static constexpr double HalfView = 18.0; // the image covers [2, 38] in x and y

  vtkSmartPointer<vtkImageData> Volume()
  {
    const int dims[3] = { 41, 41, 41 };
    return Box(dims, [](double x, double y, double z) {
      const double toCentre = std::sqrt((x - Centre) * (x - Centre) + (y - Centre) * (y - Centre) +
        (z - Floor - Height) * (z - Floor - Height));
      return std::max(Floor - z, R - toCentre);
    });
  }

  // Opaque (1) above 0.01, empty below 0: a hard surface at the field's zero.
  vtkSmartPointer<vtkVolumeProperty> Property()
  {
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(-100.0, 0.0);
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(0.01, 1.0);
    opacity->AddPoint(100.0, 1.0);
    vtkNew<vtkVolumeProperty> property;
    property->SetScalarOpacity(opacity);
    property->SetScalarOpacityUnitDistance(1.0);
    return property;
  }

  vtkSmartPointer<vtkImageData> Trace(int estimator, double& isoValue)
  {
    vtkNew<vtkPostFXVolumeReferenceAO> ao;
    ao->SetInputData(this->Volume());
    ao->SetVolumeProperty(this->Property());
    ao->SetCamera(DownCamera(Centre, Centre, 40.0, HalfView));
    ao->SetImageSize(Pixels, Pixels);
    ao->SetRadius(40.0); // beyond the sphere's far side from every floor point
    ao->SetRaysPerPixel(256);
    ao->SetSampleDistance(0.25);
    ao->SetEstimator(estimator);
    ao->Update();
    isoValue = ao->GetIsoValue();
    return ao->GetOutput();
  }
};

void ExpectSphereOverFloor(int estimator)
{
  FloatingSphere scene;
  double isoValue = 0.0;
  vtkSmartPointer<vtkImageData> image = scene.Trace(estimator, isoValue);
  vtkDataArray* occlusion = image->GetPointData()->GetArray("Occlusion");
  vtkDataArray* covered = image->GetPointData()->GetArray("Covered");
  double sum = 0.0, worst = 0.0, top = 0.0;
  int floor = 0, tops = 0;
  for (int j = 0; j < FloatingSphere::Pixels; ++j)
  {
    for (int i = 0; i < FloatingSphere::Pixels; ++i)
    {
      const vtkIdType pixel = static_cast<vtkIdType>(j) * FloatingSphere::Pixels + i;
      ASSERT_EQ(covered->GetComponent(pixel, 0), 1) << "pixel " << i << ", " << j;
      const double scale = 2.0 * FloatingSphere::HalfView / FloatingSphere::Pixels;
      const double x = FloatingSphere::Centre - FloatingSphere::HalfView + (i + 0.5) * scale;
      const double y = FloatingSphere::Centre - FloatingSphere::HalfView + (j + 0.5) * scale;
      const double rho = std::hypot(x - FloatingSphere::Centre, y - FloatingSphere::Centre);
      const double ao = occlusion->GetComponent(pixel, 0);
      if (rho < 2.0)
      {
        top += ao; // the sphere's top: nothing above it
        ++tops;
      }
      if (rho < FloatingSphere::R + 1.5)
      {
        continue; // the sphere and its silhouette
      }
      const double expected = SphereOverFloor(rho, FloatingSphere::Height, FloatingSphere::R);
      // 256 binary rays: standard deviation sqrt(e (1 - e) / 256).
      const double sigma = std::sqrt(expected * (1.0 - expected) / 256.0);
      EXPECT_NEAR(ao, expected, 5.0 * sigma + 0.01) << "floor pixel " << i << ", " << j;
      sum += ao - expected;
      worst = std::max(worst, std::abs(ao - expected));
      ++floor;
    }
  }
  std::printf("estimator %d: %d floor pixels, mean error %+.4f, largest %.4f; sphere top AO %.4f\n",
    estimator, floor, sum / floor, worst, top / tops);
  EXPECT_GT(floor, 300);
  EXPECT_LT(std::abs(sum / floor), 0.006); // 4 sigma of the mean, plus the voxels' bias
  EXPECT_LT(top / tops, 0.01);             // no self-occlusion on an open surface
  if (estimator == vtkPostFXVolumeReferenceAO::BinaryIsosurface)
  {
    EXPECT_NEAR(isoValue, 0.005, 0.001); // where the opacity ramp crosses 0.5
  }
}

// A fog layer (opacity 0.1 per unit) 4 to 8 units above an opaque floor at z = 4.
struct FogOverFloor
{
  static constexpr double Fog = 0.1;
  static constexpr double Radius = 20.0;

  static double Field(double z) { return z <= 4.0 ? -1.0 : (z >= 8.0 && z <= 12.0 ? 1.0 : 0.0); }

  // Opaque at -1 (the floor), empty at 0, fog at 1.
  static vtkSmartPointer<vtkVolumeProperty> Property()
  {
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(-1.0, 1.0);
    opacity->AddPoint(-0.98, 1.0);
    opacity->AddPoint(-0.97, 0.0);
    opacity->AddPoint(0.0, 0.0);
    opacity->AddPoint(1.0, Fog);
    vtkNew<vtkVolumeProperty> property;
    property->SetScalarOpacity(opacity);
    property->SetScalarOpacityUnitDistance(1.0);
    return property;
  }

  // The hemisphere integral of 1 - transmittance from height z0, by
  // quadrature of the field as the volume interpolates it (linear in z).
  static double Expected(vtkVolumeProperty* property, double z0)
  {
    auto extinction = [property](double z) {
      const double k = std::floor(z), f = z - k;
      const double s = Field(k) * (1.0 - f) + Field(k + 1.0) * f;
      return -std::log(1.0 - std::min(property->GetScalarOpacity()->GetValue(s), 0.999999));
    };
    const int cosines = 400;
    const double dt = 0.005;
    double ao = 0.0;
    for (int c = 0; c < cosines; ++c)
    {
      const double mu = (c + 0.5) / cosines;
      double depth = 0.0;
      for (double t = 0.5 * dt; t < Radius; t += dt)
      {
        const double z = z0 + t * mu;
        if (z > 13.0)
          break;
        depth += extinction(z) * dt;
      }
      ao += (1.0 - std::exp(-depth)) * 2.0 * mu / cosines;
    }
    return ao;
  }
};
}

TEST(PostFXVolumeReferenceAO, SphereOverFloorGivesItsSolidAngle)
{
  ExpectSphereOverFloor(vtkPostFXVolumeReferenceAO::Surface);
}

TEST(PostFXVolumeReferenceAO, BinaryIsosurfaceOfTheSphereOverFloorGivesItsSolidAngle)
{
  ExpectSphereOverFloor(vtkPostFXVolumeReferenceAO::BinaryIsosurface);
}

TEST(PostFXVolumeReferenceAO, FogSlabTransmitsAsIntegrated)
{
  const int dims[3] = { 61, 61, 21 };
  vtkSmartPointer<vtkImageData> volume =
    Box(dims, [](double, double, double z) { return FogOverFloor::Field(z); });
  vtkSmartPointer<vtkVolumeProperty> property = FogOverFloor::Property();
  for (int estimator : { static_cast<int>(vtkPostFXVolumeReferenceAO::Surface),
         static_cast<int>(vtkPostFXVolumeReferenceAO::BinaryIsosurface) })
  {
    vtkNew<vtkPostFXVolumeReferenceAO> ao;
    ao->SetInputData(volume);
    ao->SetVolumeProperty(property);
    ao->SetCamera(DownCamera(30.0, 30.0, 20.0, 2.0));
    ao->SetImageSize(8, 8);
    ao->SetRadius(FogOverFloor::Radius);
    ao->SetRaysPerPixel(256);
    ao->SetSampleDistance(0.25);
    ao->SetEstimator(estimator);
    ao->Update();
    vtkDataArray* occlusion = ao->GetOutput()->GetPointData()->GetArray("Occlusion");
    vtkDataArray* covered = ao->GetOutput()->GetPointData()->GetArray("Covered");
    // The camera rays cross the fog (accumulating 0.41 < 0.5) to the floor at
    // z = 4.025; the rays start up to a step (0.25) above it.
    const double expected = estimator == vtkPostFXVolumeReferenceAO::Surface
      ? FogOverFloor::Expected(property, 4.15)
      : 0.0; // the isosurface is the floor alone: the fog is below the threshold
    double sum = 0.0;
    for (vtkIdType i = 0; i < occlusion->GetNumberOfTuples(); ++i)
    {
      ASSERT_EQ(covered->GetComponent(i, 0), 1) << "pixel " << i;
      EXPECT_NEAR(occlusion->GetComponent(i, 0), expected, 0.06) << "pixel " << i;
      sum += occlusion->GetComponent(i, 0);
    }
    const double mean = sum / occlusion->GetNumberOfTuples();
    std::printf("estimator %d: fog slab AO %.4f, integrated %.4f\n", estimator, mean, expected);
    EXPECT_NEAR(mean, expected, 0.01);
  }
  EXPECT_GT(FogOverFloor::Expected(property, 4.15), 0.2); // the fog does occlude
}

// Both estimators report progress and stop between chunks of rows when aborted
// (8 rows a chunk for the march, 16 for the isosurface's Embree trace).
TEST(PostFXVolumeReferenceAO, AbortStopsBetweenChunksOfRows)
{
  FloatingSphere scene;
  for (int estimator : { static_cast<int>(vtkPostFXVolumeReferenceAO::Surface),
         static_cast<int>(vtkPostFXVolumeReferenceAO::BinaryIsosurface) })
  {
    vtkNew<vtkPostFXVolumeReferenceAO> ao;
    ao->SetInputData(scene.Volume());
    ao->SetVolumeProperty(scene.Property());
    ao->SetCamera(
      DownCamera(FloatingSphere::Centre, FloatingSphere::Centre, 40.0, FloatingSphere::HalfView));
    ao->SetImageSize(FloatingSphere::Pixels, FloatingSphere::Pixels);
    ao->SetRaysPerPixel(4);
    ao->SetEstimator(estimator);
    int reports = 0;
    vtkNew<vtkCallbackCommand> observer;
    observer->SetClientData(&reports);
    observer->SetCallback([](vtkObject* caller, unsigned long, void* count, void* progress) {
      ++*static_cast<int*>(count);
      if (*static_cast<double*>(progress) > 0.0)
      {
        static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn();
      }
    });
    ao->AddObserver(vtkCommand::ProgressEvent, observer);
    ao->GetExecutive()->Update();
    EXPECT_GE(reports, 1) << "estimator " << estimator;
    vtkDataArray* covered = ao->GetOutput()->GetPointData()->GetArray("Covered");
    ASSERT_NE(covered, nullptr);
    const int chunk = estimator == vtkPostFXVolumeReferenceAO::Surface ? 8 : 16;
    for (int j = 0; j < FloatingSphere::Pixels; ++j)
    {
      // Every pixel sees the floor or the sphere; rows past the first chunk were never traced.
      EXPECT_EQ(covered->GetComponent(static_cast<vtkIdType>(j) * FloatingSphere::Pixels + 3, 0),
        j < chunk ? 1 : 0)
        << "estimator " << estimator << ", row " << j;
    }
  }
}

TEST(PostFXVolumeReferenceAO, SharpSurfaceIsFoundBetweenSteps)
{
  // A sharp ridged surface moved down by fractions of a step: the surface
  // point moves with it, so each pixel's occlusion (the same rays, from the
  // same place relative to the surface) stays put. Taken at the whole step
  // that reaches the threshold, it moves by up to a step instead (measured:
  // RMS change 0.009-0.019 against 0.0006-0.0007 bisected).
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(10.0, 0.0);
  opacity->AddPoint(10.1, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.0);
  const int dims[3] = { 21, 21, 41 };
  std::vector<double> first;
  double largest = 0.0;
  for (double shift : { 0.0, 0.1, 0.2, 0.3, 0.4 })
  {
    // The surface at z = 20 - shift + 3 cos(0.3 x): ridges, so that the
    // occlusion varies with the height the rays start at.
    vtkSmartPointer<vtkImageData> volume = Box(dims, [shift](double x, double, double z) {
      return std::max(0.0, 30.0 - shift - z + 3.0 * std::cos(0.3 * x));
    });
    vtkNew<vtkPostFXVolumeReferenceAO> ao;
    ao->SetInputData(volume);
    ao->SetVolumeProperty(property);
    ao->SetCamera(DownCamera(10.0, 10.0, 40.0, 6.0));
    ao->SetImageSize(16, 16);
    ao->SetRadius(4.0);
    ao->SetRaysPerPixel(32);
    ao->SetSampleDistance(0.5);
    ao->Update();
    vtkDataArray* occlusion = ao->GetOutput()->GetPointData()->GetArray("Occlusion");
    double squares = 0.0;
    for (vtkIdType i = 0; i < occlusion->GetNumberOfTuples(); ++i)
    {
      if (first.size() < static_cast<size_t>(occlusion->GetNumberOfTuples()))
      {
        first.push_back(occlusion->GetComponent(i, 0));
      }
      squares += std::pow(occlusion->GetComponent(i, 0) - first[i], 2);
    }
    const double rms = std::sqrt(squares / occlusion->GetNumberOfTuples());
    std::printf("shift %.1f: mean occlusion %.4f, RMS change %.4f\n", shift, Mean(occlusion), rms);
    EXPECT_GT(Mean(occlusion), 0.005) << "the ridges occlude";
    largest = std::max(largest, rms);
  }
  EXPECT_LT(largest, 0.003);
}
