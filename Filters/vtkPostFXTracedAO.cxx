#include "vtkPostFXTracedAO.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>

//------------------------------------------------------------------------------
vtkPostFXTracedAO::vtkPostFXTracedAO() = default;

//------------------------------------------------------------------------------
vtkPostFXTracedAO::~vtkPostFXTracedAO() = default;

//------------------------------------------------------------------------------
void vtkPostFXTracedAO::SetOutputImageInformation(vtkInformation* outInfo, int width, int height)
{
  const int extent[6] = { 0, width - 1, 0, height - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::SPACING(), 1.0, 1.0, 1.0);
  outInfo->Set(vtkDataObject::ORIGIN(), 0.0, 0.0, 0.0);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
}

//------------------------------------------------------------------------------
vtkPostFXTracedAO::OcclusionImage vtkPostFXTracedAO::AllocateOutput(
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  return AllocateOutput(
    vtkImageData::GetData(outInfo), extent[1] - extent[0] + 1, extent[3] - extent[2] + 1);
}

//------------------------------------------------------------------------------
vtkPostFXTracedAO::OcclusionImage vtkPostFXTracedAO::AllocateOutput(
  vtkImageData* output, int width, int height)
{
  output->SetExtent(0, width - 1, 0, height - 1, 0, 0);
  output->AllocateScalars(VTK_FLOAT, 1);
  auto* occlusion = vtkFloatArray::SafeDownCast(output->GetPointData()->GetScalars());
  occlusion->SetName("Occlusion");
  occlusion->FillValue(0.0f);
  vtkNew<vtkUnsignedCharArray> covered;
  covered->SetName("Covered");
  covered->SetNumberOfTuples(output->GetNumberOfPoints());
  covered->FillValue(0);
  output->GetPointData()->AddArray(covered);
  return { occlusion->GetPointer(0), covered->GetPointer(0), width, height };
}

//------------------------------------------------------------------------------
void vtkPostFXTracedAO::TraceRows(
  int width, int height, int rowsPerChunk, const std::function<void(vtkIdType)>& trace)
{
  rowsPerChunk = std::max(rowsPerChunk, 1);
  for (int row = 0; row < height && !this->GetAbortExecute(); row += rowsPerChunk)
  {
    const int endRow = std::min(row + rowsPerChunk, height);
    vtkSMPTools::For(static_cast<vtkIdType>(row) * width, static_cast<vtkIdType>(endRow) * width,
      [&trace](vtkIdType begin, vtkIdType end) {
        for (vtkIdType pixel = begin; pixel < end; ++pixel)
        {
          trace(pixel);
        }
      });
    this->UpdateProgress(static_cast<double>(endRow) / height);
  }
}

//------------------------------------------------------------------------------
void vtkPostFXTracedAO::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "RaysPerPixel: " << this->RaysPerPixel << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
