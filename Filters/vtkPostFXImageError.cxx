#include "vtkPostFXImageError.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkPostFXImageError);

//------------------------------------------------------------------------------
vtkPostFXImageError::vtkPostFXImageError()
{
  this->SetNumberOfInputPorts(3);
}

//------------------------------------------------------------------------------
int vtkPostFXImageError::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
struct Plane
{
  int Width = 0;
  int Height = 0;
  std::vector<double> Values;
  double At(int x, int y) const { return this->Values[static_cast<size_t>(y) * this->Width + x]; }
};

bool ToPlane(vtkImageData* image, Plane& plane)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  plane.Width = dims[0];
  plane.Height = dims[1] * dims[2];
  plane.Values.resize(static_cast<size_t>(scalars->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    plane.Values[i] = scalars->GetComponent(i, 0);
  }
  return true;
}
}

//------------------------------------------------------------------------------
int vtkPostFXImageError::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0]);
  vtkImageData* reference = vtkImageData::GetData(inputVector[1]);
  vtkImageData* maskImage = inputVector[2]->GetNumberOfInformationObjects()
    ? vtkImageData::GetData(inputVector[2])
    : nullptr;
  vtkImageData* output = vtkImageData::GetData(outputVector);

  Plane a, b, m;
  if (!ToPlane(image, a) || !ToPlane(reference, b))
  {
    vtkErrorMacro("Both the image and the reference need point scalars.");
    return 0;
  }
  const bool hasMask = maskImage != nullptr;
  if (hasMask && !ToPlane(maskImage, m))
  {
    vtkErrorMacro("The mask needs point scalars.");
    return 0;
  }
  if (a.Values.size() != b.Values.size() || (hasMask && m.Values.size() != a.Values.size()))
  {
    vtkErrorMacro("Image, reference and mask must have the same dimensions.");
    return 0;
  }
  auto covered = [&](int x, int y) { return !hasMask || m.At(x, y) != 0.0; };

  output->CopyStructure(image);
  vtkNew<vtkFloatArray> difference;
  difference->SetName("AbsoluteError");
  difference->SetNumberOfTuples(static_cast<vtkIdType>(a.Values.size()));

  double sumSquared = 0.0, sumAbsolute = 0.0, maxError = 0.0;
  vtkIdType count = 0;
  for (int y = 0; y < a.Height; ++y)
  {
    for (int x = 0; x < a.Width; ++x)
    {
      const size_t i = static_cast<size_t>(y) * a.Width + x;
      const double error = covered(x, y) ? std::abs(a.Values[i] - b.Values[i]) : 0.0;
      difference->SetValue(static_cast<vtkIdType>(i), static_cast<float>(error));
      if (covered(x, y))
      {
        sumSquared += error * error;
        sumAbsolute += error;
        maxError = std::max(maxError, error);
        ++count;
      }
    }
  }
  output->GetPointData()->SetScalars(difference);

  this->NumberOfComparedPixels = count;
  if (count == 0)
  {
    vtkWarningMacro("The mask covers no pixel: all metrics are 0.");
    this->RMSE = this->MeanAbsoluteError = this->MaxError = this->PSNR = 0.0;
    this->SSIM = 1.0;
    return 1;
  }
  this->RMSE = std::sqrt(sumSquared / count);
  this->MeanAbsoluteError = sumAbsolute / count;
  this->MaxError = maxError;
  this->PSNR = this->RMSE > 0.0 ? 20.0 * std::log10(this->PeakValue / this->RMSE)
                                : std::numeric_limits<double>::infinity();

  // SSIM (Wang et al. 2004, eq. 13) on 7x7 windows, masked pixels only.
  const double c1 = std::pow(0.01 * this->PeakValue, 2.0);
  const double c2 = std::pow(0.03 * this->PeakValue, 2.0);
  const int half = 3;
  double ssimSum = 0.0;
  vtkIdType windows = 0;
  for (int y = 0; y < a.Height; ++y)
  {
    for (int x = 0; x < a.Width; ++x)
    {
      if (!covered(x, y))
      {
        continue;
      }
      double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
      int n = 0;
      for (int wy = std::max(0, y - half); wy <= std::min(a.Height - 1, y + half); ++wy)
      {
        for (int wx = std::max(0, x - half); wx <= std::min(a.Width - 1, x + half); ++wx)
        {
          if (!covered(wx, wy))
          {
            continue;
          }
          const double va = a.At(wx, wy), vb = b.At(wx, wy);
          sa += va;
          sb += vb;
          saa += va * va;
          sbb += vb * vb;
          sab += va * vb;
          ++n;
        }
      }
      const double ma = sa / n, mb = sb / n;
      const double va = std::max(0.0, saa / n - ma * ma), vb = std::max(0.0, sbb / n - mb * mb);
      const double cov = sab / n - ma * mb;
      ssimSum +=
        ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++windows;
    }
  }
  this->SSIM = ssimSum / windows;
  return 1;
}

//------------------------------------------------------------------------------
void vtkPostFXImageError::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PeakValue: " << this->PeakValue << "\n";
  os << indent << "RMSE: " << this->RMSE << "\n";
  os << indent << "MeanAbsoluteError: " << this->MeanAbsoluteError << "\n";
  os << indent << "MaxError: " << this->MaxError << "\n";
  os << indent << "PSNR: " << this->PSNR << "\n";
  os << indent << "SSIM: " << this->SSIM << "\n";
  os << indent << "NumberOfComparedPixels: " << this->NumberOfComparedPixels << "\n";
}
