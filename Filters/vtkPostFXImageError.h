/**
 * @class   vtkPostFXImageError
 * @brief   Error metrics between an image and a reference over a mask.
 *
 * Input 0 is the image under test, input 1 the reference, optional input 2 a
 * mask (a pixel counts where the mask's first component is non-zero; without a
 * mask every pixel counts). All three must have the same dimensions. The first
 * scalar component of each is compared.
 *
 * After Update(): RMSE, mean absolute error, maximum absolute error, PSNR
 * (dB, for signals with the range PeakValue; +inf for identical images) and
 * SSIM (mean of the structural similarity over 7x7 windows centred on masked
 * pixels, with the usual constants C1 = (0.01 L)^2, C2 = (0.03 L)^2). The
 * output is the absolute difference image (0 outside the mask).
 */
#ifndef vtkPostFXImageError_h
#define vtkPostFXImageError_h

#include "PostFXFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class POSTFXFILTERS_EXPORT vtkPostFXImageError : public vtkImageAlgorithm
{
public:
  static vtkPostFXImageError* New();
  vtkTypeMacro(vtkPostFXImageError, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Convenience: the reference image (input port 1). */
  void SetReferenceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetReferenceData(vtkDataObject* image) { this->SetInputData(1, image); }
  /** Convenience: the optional mask (input port 2). */
  void SetMaskConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetMaskData(vtkDataObject* image) { this->SetInputData(2, image); }

  ///@{
  /** Range of the signal for PSNR and SSIM. Default 1 (AO and colors in [0, 1]). */
  vtkSetClampMacro(PeakValue, double, 1e-30, 1e30);
  vtkGetMacro(PeakValue, double);
  ///@}

  ///@{
  /** Results of the last update. */
  vtkGetMacro(RMSE, double);
  vtkGetMacro(MeanAbsoluteError, double);
  vtkGetMacro(MaxError, double);
  vtkGetMacro(PSNR, double);
  vtkGetMacro(SSIM, double);
  vtkGetMacro(NumberOfComparedPixels, vtkIdType);
  ///@}

protected:
  vtkPostFXImageError();
  ~vtkPostFXImageError() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double PeakValue = 1.0;
  double RMSE = 0.0;
  double MeanAbsoluteError = 0.0;
  double MaxError = 0.0;
  double PSNR = 0.0;
  double SSIM = 1.0;
  vtkIdType NumberOfComparedPixels = 0;

private:
  vtkPostFXImageError(const vtkPostFXImageError&) = delete;
  void operator=(const vtkPostFXImageError&) = delete;
};

#endif
