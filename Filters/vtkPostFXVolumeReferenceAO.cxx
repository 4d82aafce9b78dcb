#include "vtkPostFXVolumeReferenceAO.h"

#include "vtkPostFXAOTracing.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolumeProperty.h"

#include <array>

vtkStandardNewMacro(vtkPostFXVolumeReferenceAO);
vtkCxxSetObjectMacro(vtkPostFXVolumeReferenceAO, VolumeProperty, vtkVolumeProperty);
vtkCxxSetObjectMacro(vtkPostFXVolumeReferenceAO, Camera, vtkCamera);

namespace
{
using namespace vtkPostFXAOTracing;

// The volume as the marches read it: trilinear scalars, opacity through a
// table of the transfer function (vtkPiecewiseFunction is not read from threads).
struct Volume
{
  std::vector<float> Scalars;
  int Dims[3] = { 0, 0, 0 };
  dvec3 Origin{ 0.0 }, Spacing{ 1.0 }, Low{ 0.0 }, High{ 0.0 };
  std::vector<double> OpacityTable;
  double Range[2] = { 0.0, 1.0 };
  double Step = 1.0;         // world units
  double UnitDistance = 1.0; // vtkVolumeProperty::GetScalarOpacityUnitDistance

  bool Inside(const dvec3& p) const
  {
    return p.x >= Low.x && p.y >= Low.y && p.z >= Low.z && p.x <= High.x && p.y <= High.y &&
      p.z <= High.z;
  }

  double Scalar(const dvec3& p) const
  {
    const dvec3 g =
      glm::clamp((p - Origin) / Spacing, dvec3(0.0), dvec3(Dims[0] - 1, Dims[1] - 1, Dims[2] - 1));
    const int i = std::min(static_cast<int>(g.x), std::max(Dims[0] - 2, 0));
    const int j = std::min(static_cast<int>(g.y), std::max(Dims[1] - 2, 0));
    const int k = std::min(static_cast<int>(g.z), std::max(Dims[2] - 2, 0));
    const dvec3 f = g - dvec3(i, j, k);
    auto at = [this](int x, int y, int z) {
      x = std::min(x, Dims[0] - 1);
      y = std::min(y, Dims[1] - 1);
      z = std::min(z, Dims[2] - 1);
      return static_cast<double>(Scalars[(static_cast<size_t>(z) * Dims[1] + y) * Dims[0] + x]);
    };
    const double c00 = at(i, j, k) * (1 - f.x) + at(i + 1, j, k) * f.x;
    const double c10 = at(i, j + 1, k) * (1 - f.x) + at(i + 1, j + 1, k) * f.x;
    const double c01 = at(i, j, k + 1) * (1 - f.x) + at(i + 1, j, k + 1) * f.x;
    const double c11 = at(i, j + 1, k + 1) * (1 - f.x) + at(i + 1, j + 1, k + 1) * f.x;
    return (c00 * (1 - f.y) + c10 * f.y) * (1 - f.z) + (c01 * (1 - f.y) + c11 * f.y) * f.z;
  }

  // The transfer function's opacity at p (0 outside the volume).
  double Opacity(const dvec3& p) const
  {
    if (!Inside(p))
    {
      return 0.0;
    }
    const double span = Range[1] > Range[0] ? Range[1] - Range[0] : 1.0;
    const double x =
      glm::clamp((Scalar(p) - Range[0]) / span, 0.0, 1.0) * (OpacityTable.size() - 1);
    const size_t i = std::min(static_cast<size_t>(x), OpacityTable.size() - 2);
    const double f = x - i;
    return OpacityTable[i] * (1 - f) + OpacityTable[i + 1] * f;
  }

  // A sample's opacity over a step of `length`, as the ray casters correct it.
  double StepOpacity(const dvec3& p, double length) const
  {
    const double a = Opacity(p);
    return a >= 1.0 ? 1.0 : 1.0 - std::pow(1.0 - a, length / UnitDistance);
  }

  // How far above p along n the occlusion rays start: in steps, at least one,
  // until the opacity is below 5% of the threshold or two voxels are crossed.
  double Lift(const dvec3& p, const dvec3& n, double threshold) const
  {
    const double most = 2.0 * std::max({ Spacing.x, Spacing.y, Spacing.z });
    double lift = Step;
    while (lift < most && Opacity(p + lift * n) >= 0.05 * threshold)
    {
      lift += Step;
    }
    return lift;
  }

  // Where in the step before the sample at o + t d that reached `threshold`
  // (from `before`) the threshold is reached: bisected on the sample's
  // opacity, as the GPU capture does, so that the surface does not move in
  // whole steps (rings on soft volumes).
  double Crossing(const dvec3& o, const dvec3& d, double t, double before, double threshold) const
  {
    double missed = t - Step, reached = t;
    for (int i = 0; i < 6; ++i)
    {
      const double middle = 0.5 * (missed + reached);
      if (before + (1.0 - before) * StepOpacity(o + middle * d, Step) >= threshold)
      {
        reached = middle;
      }
      else
      {
        missed = middle;
      }
    }
    return reached;
  }

  // Transmittance along w over `length` from p (within the box), midpoint samples of Step.
  double Transmittance(const dvec3& p, const dvec3& w, double length) const;

  // The scalar where the opacity table first crosses `threshold` going up the
  // range (linear between table entries); NaN if it never does.
  double IsoValue(double threshold) const
  {
    const double span = Range[1] > Range[0] ? Range[1] - Range[0] : 1.0;
    for (size_t i = 1; i < OpacityTable.size(); ++i)
    {
      const double low = OpacityTable[i - 1], high = OpacityTable[i];
      if ((low < threshold) != (high < threshold))
      {
        const double f = (i - 1 + (threshold - low) / (high - low)) / (OpacityTable.size() - 1);
        return Range[0] + f * span;
      }
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  // The scalar gradient's direction (central differences, one spacing),
  // (0, 0, 0) where the scalars are flat; the caller turns it to the viewer.
  // The opacity's gradient would be as good on smooth data but is quantized
  // where the transfer function is a step.
  dvec3 Normal(const dvec3& p) const
  {
    dvec3 g;
    for (int a = 0; a < 3; ++a)
    {
      dvec3 h(0.0);
      h[a] = Spacing[a];
      g[a] = Scalar(p + h) - Scalar(p - h);
    }
    const double length = glm::length(g);
    return length > 1e-12 ? g / length : dvec3(0.0);
  }
};

// The entry and exit distances of a ray in the box [low, high], false if it misses.
bool ClipToBox(
  const dvec3& o, const dvec3& d, const dvec3& low, const dvec3& high, double& t0, double& t1)
{
  for (int a = 0; a < 3; ++a)
  {
    if (std::abs(d[a]) < 1e-300)
    {
      if (o[a] < low[a] || o[a] > high[a])
      {
        return false;
      }
      continue;
    }
    double n = (low[a] - o[a]) / d[a], f = (high[a] - o[a]) / d[a];
    if (n > f)
    {
      std::swap(n, f);
    }
    t0 = std::max(t0, n);
    t1 = std::min(t1, f);
  }
  return t0 <= t1;
}

double Volume::Transmittance(const dvec3& p, const dvec3& w, double length) const
{
  double enter = 0.0, exit = length;
  if (!ClipToBox(p, w, Low, High, enter, exit))
  {
    return 1.0; // the ray never enters the volume
  }
  double t = 1.0;
  for (double s = enter; s < exit && t > 0.0; s += Step)
  {
    const double l = std::min(Step, exit - s);
    t *= 1.0 - StepOpacity(p + (s + 0.5 * l) * w, l);
  }
  return t;
}
}

//------------------------------------------------------------------------------
vtkPostFXVolumeReferenceAO::vtkPostFXVolumeReferenceAO()
{
  this->SetNumberOfInputPorts(1);
}

//------------------------------------------------------------------------------
vtkPostFXVolumeReferenceAO::~vtkPostFXVolumeReferenceAO()
{
  this->SetVolumeProperty(nullptr);
  this->SetCamera(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkPostFXVolumeReferenceAO::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  for (vtkObject* o :
    { static_cast<vtkObject*>(this->Camera), static_cast<vtkObject*>(this->VolumeProperty) })
  {
    t = o ? std::max(t, o->GetMTime()) : t;
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkPostFXVolumeReferenceAO::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkPostFXVolumeReferenceAO::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (this->ImageSize[0] < 1 || this->ImageSize[1] < 1)
  {
    vtkErrorMacro("ImageSize " << this->ImageSize[0] << "x" << this->ImageSize[1]
                               << ": both must be positive.");
    return 0;
  }
  SetOutputImageInformation(
    outputVector->GetInformationObject(0), this->ImageSize[0], this->ImageSize[1]);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPostFXVolumeReferenceAO::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole volume, whatever part of the image is asked for.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPostFXVolumeReferenceAO::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const OcclusionImage values = AllocateOutput(outputVector);
  const int width = values.Width, height = values.Height;

  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkDataArray* scalars = input ? input->GetPointData()->GetScalars() : nullptr;
  if (!this->Camera || !this->VolumeProperty || !this->VolumeProperty->GetScalarOpacity(0))
  {
    vtkErrorMacro("No camera or no volume property with a scalar opacity.");
    return 0;
  }
  int dims[3] = { 0, 0, 0 };
  if (input)
  {
    input->GetDimensions(dims);
  }
  if (!scalars || dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkWarningMacro("The volume has no scalars or fewer than 2 samples along an axis: "
                    "the image is empty (no occlusion, nothing covered).");
    return 1;
  }

  Volume v;
  std::copy(dims, dims + 3, v.Dims);
  v.Scalars.resize(static_cast<size_t>(scalars->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    v.Scalars[i] = static_cast<float>(scalars->GetComponent(i, 0));
  }
  double origin[3], spacing[3], bounds[6];
  input->GetOrigin(origin);
  input->GetSpacing(spacing);
  input->GetBounds(bounds);
  v.Origin = glm::make_vec3(origin);
  v.Spacing = glm::abs(glm::make_vec3(spacing));
  v.Low = dvec3(bounds[0], bounds[2], bounds[4]);
  v.High = dvec3(bounds[1], bounds[3], bounds[5]);
  scalars->GetRange(v.Range, 0);
  v.OpacityTable.resize(4096);
  this->VolumeProperty->GetScalarOpacity(0)->GetTable(v.Range[0],
    v.Range[1] > v.Range[0] ? v.Range[1] : v.Range[0] + 1.0,
    static_cast<int>(v.OpacityTable.size()), v.OpacityTable.data());
  v.UnitDistance = std::max(this->VolumeProperty->GetScalarOpacityUnitDistance(0), 1e-30);
  v.Step = this->SampleDistance > 0.0 ? this->SampleDistance
                                      : 0.5 * std::min({ v.Spacing.x, v.Spacing.y, v.Spacing.z });

  if (this->Estimator == BinaryIsosurface)
  {
    this->IsoValue = v.IsoValue(this->OpacityThreshold);
    return this->TraceIsosurface(input, values) ? 1 : 0;
  }

  vtkNew<vtkMatrix4x4> ndcToWorld;
  ndcToWorld->DeepCopy(this->Camera->GetCompositeProjectionTransformMatrix(
    static_cast<double>(width) / height, -1, 1));
  ndcToWorld->Invert();
  const double threshold = this->OpacityThreshold;
  const double radius = this->Radius;
  const int rays = this->RaysPerPixel;
  const unsigned int seed = this->Seed;

  auto trace = [&](vtkIdType pixel) {
    const int i = static_cast<int>(pixel % width), j = static_cast<int>(pixel / width);
    dvec3 ends[2];
    for (int e = 0; e < 2; ++e)
    {
      const double ndc[4] = { 2.0 * (i + 0.5) / width - 1.0, 2.0 * (j + 0.5) / height - 1.0,
        e == 0 ? -1.0 : 1.0, 1.0 };
      double world[4];
      ndcToWorld->MultiplyPoint(ndc, world);
      ends[e] = dvec3(world[0], world[1], world[2]) / world[3];
    }
    const dvec3 d = glm::normalize(ends[1] - ends[0]);
    double t0 = 0.0, t1 = glm::length(ends[1] - ends[0]);
    if (!ClipToBox(ends[0], d, v.Low, v.High, t0, t1))
    {
      return;
    }
    double accumulated = 0.0;
    for (double t = t0; t <= t1; t += v.Step)
    {
      const double before = accumulated;
      accumulated += (1.0 - accumulated) * v.StepOpacity(ends[0] + t * d, v.Step);
      if (accumulated < threshold)
      {
        continue;
      }
      const dvec3 p = ends[0] + v.Crossing(ends[0], d, t, before, threshold) * d;
      dvec3 n = v.Normal(p);
      if (glm::dot(n, -d) <= 0.0)
      {
        n = glm::dot(n, n) > 0.0 ? -n : -d; // flat scalars: face the viewer
      }
      // p lies inside the material that stopped the camera ray: the rays
      // start where its boundary layer ends above p (see the header).
      const dvec3 start = p + v.Lift(p, n, threshold) * n;
      const glm::dmat3 frame = TangentFrame(n);
      SplitMix64 random(SplitMix64::Mix(SplitMix64::Mix(seed) + static_cast<std::uint64_t>(pixel)));
      double occlusion = 0.0;
      for (int k = 0; k < rays; ++k)
      {
        const double u1 = random.NextDouble(), u2 = random.NextDouble();
        const double r = std::sqrt(u1), phi = 2.0 * vtkMath::Pi() * u2;
        const dvec3 w = frame * dvec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(1.0 - u1));
        occlusion += 1.0 - v.Transmittance(start, w, radius);
      }
      values.Occlusion[pixel] = static_cast<float>(occlusion / rays);
      values.Covered[pixel] = 1;
      return;
    }
  };
  this->TraceRows(width, height, 8, trace);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkPostFXVolumeReferenceAO::TraceIsosurface(vtkImageData* input, const OcclusionImage& values)
{
  if (std::isnan(this->IsoValue))
  {
    vtkWarningMacro("The opacity never crosses OpacityThreshold over the scalar range: no "
                    "isosurface, the image is empty (no occlusion, nothing covered).");
    return true;
  }
  vtkNew<vtkImageData> volume;
  volume->ShallowCopy(input);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(volume);
  contour->SetValue(0, this->IsoValue);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  TriangleMesh mesh;
  vtkNew<vtkMatrix4x4> identity;
  if (!mesh.Append(contour->GetOutput(), identity))
  {
    vtkErrorMacro(
      "The isosurface has more than 2^32 vertices, more than Embree's indices address.");
    return false;
  }
  if (mesh.Triangles.empty())
  {
    return true; // nothing at the isovalue: nothing covered
  }
  EmbreeScene bvh;
  if (!bvh.Build(mesh))
  {
    vtkErrorMacro("Embree could not build the isosurface: " << bvh.GetError());
    return false;
  }
  PixelTracer tracer;
  tracer.Scene = bvh.Get();
  tracer.Mesh = &mesh;
  tracer.SetCamera(this->Camera, values.Width, values.Height);
  tracer.Radius = this->Radius;
  tracer.Rays = this->RaysPerPixel;
  tracer.Seed = this->Seed;
  this->TraceRows(values.Width, values.Height, 16,
    [&](vtkIdType pixel) { tracer.Trace(pixel, values.Occlusion[pixel], values.Covered[pixel]); });
  return true;
}

//------------------------------------------------------------------------------
void vtkPostFXVolumeReferenceAO::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  PrintObject(os, indent, "VolumeProperty", this->VolumeProperty);
  PrintObject(os, indent, "Camera", this->Camera);
  os << indent << "ImageSize: " << this->ImageSize[0] << "x" << this->ImageSize[1] << "\n";
  os << indent << "OpacityThreshold: " << this->OpacityThreshold << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance
     << (this->SampleDistance > 0.0 ? "" : " (half the smallest spacing)") << "\n";
  os << indent << "Estimator: " << (this->Estimator == Surface ? "Surface" : "BinaryIsosurface")
     << "\n";
  os << indent << "IsoValue: " << this->IsoValue << "\n";
}
