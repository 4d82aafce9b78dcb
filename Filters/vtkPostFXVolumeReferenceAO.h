/**
 * @class   vtkPostFXVolumeReferenceAO
 * @brief   Ray-marched ambient occlusion of a volume's first surface: the reference for volume AO.
 *
 * The input is a vtkImageData (axis-aligned: its direction matrix is ignored)
 * rendered with a vtkVolumeProperty's scalar opacity (composite blending). For
 * every pixel of the camera's view the primary ray is marched with
 * SampleDistance; each sample's opacity is the transfer function's, corrected
 * for the step as VTK's ray casters do, 1 - (1 - a)^(step / unit distance),
 * and accumulated front to back. Where the accumulated opacity first
 * reaches OpacityThreshold (the step it happens in bisected six times on the
 * sample's opacity) is the visible point p (what PostFX's volume capture
 * gives the screen-space methods, found the same way), with the normal n along
 * the scalar gradient, turned to the viewer. Its occlusion is
 *
 *   AO(p) = (1/pi) * integral over the hemisphere about n of (1 - T_R(p, w)) (n . w) dw
 *
 * with T_R the transmittance through the opacity along w over Radius, marched
 * with the same SampleDistance, estimated with RaysPerPixel cosine-distributed
 * rays (unbiased for the marched transmittance). The rays start above p
 * along n, at the first SampleDistance step where the opacity is below 5% of
 * OpacityThreshold (at least one step, at most two voxel spacings): p lies
 * inside the material that stopped the camera ray, whose own boundary layer
 * would otherwise occlude it, most along grazing rays (the volume's
 * counterpart of the mesh reference's ray offset). Volume AO after
 * Hernell, Ljung and Ynnerman, "Local Ambient Occlusion in Direct Volume
 * Rendering", TVCG 2010. This is the Surface estimator (the default).
 *
 * The BinaryIsosurface estimator applies the mesh reference's rule instead:
 * the isosurface at the scalar where the transfer function's opacity first
 * crosses OpacityThreshold (IsoValue; vtkFlyingEdges3D), traced with Embree as
 * vtkPostFXReferenceAO traces triangles, with binary visibility within Radius.
 * Semi-transparent material below the threshold neither occludes nor is seen.
 * docs/algorithms.md has both estimators and the closed forms the tests check.
 *
 * Output: ImageSize pixels, row 0 at the bottom, point data "Occlusion"
 * (scalars, float, 0 where no surface) and "Covered" (1 where the threshold
 * was reached). Each pixel draws from its own random sequence (Seed, pixel):
 * results do not depend on the number of threads. Rows are traced in chunks,
 * in parallel with vtkSMPTools, with progress and AbortExecute between chunks.
 */
#ifndef vtkPostFXVolumeReferenceAO_h
#define vtkPostFXVolumeReferenceAO_h

#include "PostFXFiltersModule.h" // For export macro
#include "vtkMath.h"             // For vtkMath::Nan
#include "vtkPostFXTracedAO.h"

class vtkCamera;
class vtkVolumeProperty;

class POSTFXFILTERS_EXPORT vtkPostFXVolumeReferenceAO : public vtkPostFXTracedAO
{
public:
  static vtkPostFXVolumeReferenceAO* New();
  vtkTypeMacro(vtkPostFXVolumeReferenceAO, vtkPostFXTracedAO);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Output size in pixels; both must be positive. Default 256x256. */
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  ///@{
  /** The transfer functions (the scalar opacity is read). Default none (an error). */
  virtual void SetVolumeProperty(vtkVolumeProperty* property);
  vtkGetObjectMacro(VolumeProperty, vtkVolumeProperty);
  ///@}

  ///@{
  /** The camera the volume is seen with. Default none (an error). */
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /**
   * Accumulated opacity at which a camera ray has its surface (as
   * vtkPostFXSSAOPass::SetVolumeOpacityThreshold). Default 0.5; clamped to [0.01, 0.99].
   */
  vtkSetClampMacro(OpacityThreshold, double, 0.01, 0.99);
  vtkGetMacro(OpacityThreshold, double);
  ///@}

  ///@{
  /**
   * Step of every march, in world units; 0 (default): half the smallest
   * spacing, as vtkGPUVolumeRayCastMapper's automatic sample distance.
   */
  vtkSetClampMacro(SampleDistance, double, 0.0, 1e30);
  vtkGetMacro(SampleDistance, double);
  ///@}

  /** The two estimators (see the class description). */
  enum EstimatorType
  {
    Surface = 0,         // 1 - transmittance from the first surface, through the opacity
    BinaryIsosurface = 1 // binary visibility of the isosurface, traced with Embree
  };

  ///@{
  /** Which estimator runs. Default Surface. */
  vtkSetClampMacro(Estimator, int, Surface, BinaryIsosurface);
  vtkGetMacro(Estimator, int);
  void SetEstimatorToSurface() { this->SetEstimator(Surface); }
  void SetEstimatorToBinaryIsosurface() { this->SetEstimator(BinaryIsosurface); }
  ///@}

  /**
   * The scalar of the last BinaryIsosurface run's isosurface: where the
   * transfer function's opacity first crosses OpacityThreshold going up the
   * scalar range (either way: a solid may be the low scalars). NaN before a
   * run, or when the opacity never crosses it.
   */
  vtkGetMacro(IsoValue, double);

  /** Includes the camera and the volume property. */
  vtkMTimeType GetMTime() override;

protected:
  vtkPostFXVolumeReferenceAO();
  ~vtkPostFXVolumeReferenceAO() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The BinaryIsosurface estimator: the isosurface at IsoValue, traced as the mesh reference
  // traces.
  bool TraceIsosurface(vtkImageData* input, const OcclusionImage& values);

  vtkVolumeProperty* VolumeProperty = nullptr;
  vtkCamera* Camera = nullptr;
  double OpacityThreshold = 0.5;
  double SampleDistance = 0.0;
  int Estimator = Surface;
  double IsoValue = vtkMath::Nan();
  int ImageSize[2] = { 256, 256 };

private:
  vtkPostFXVolumeReferenceAO(const vtkPostFXVolumeReferenceAO&) = delete;
  void operator=(const vtkPostFXVolumeReferenceAO&) = delete;
};

#endif
