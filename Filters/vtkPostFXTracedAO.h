/**
 * @class   vtkPostFXTracedAO
 * @brief   Superclass of the reference AO filters: the estimator's settings and its parallel trace.
 *
 * Each reference estimates, for the visible point p of every pixel with the
 * normal n,
 *
 *   AO(p) = (1/pi) * integral over the hemisphere about n of O_R(p, w) (n . w) dw
 *
 * where O_R is what blocks the ray from p along w within Radius (binary
 * visibility for surfaces, 1 - transmittance for volumes), with RaysPerPixel
 * cosine-distributed rays. Each pixel draws from its own random sequence,
 * seeded from (Seed, pixel index), so results do not depend on the number of
 * threads. Subclasses say what the scene is and how one pixel is traced;
 * TraceRows runs them over the image.
 */
#ifndef vtkPostFXTracedAO_h
#define vtkPostFXTracedAO_h

#include "PostFXFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <functional> // For TraceRows

class POSTFXFILTERS_EXPORT vtkPostFXTracedAO : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(vtkPostFXTracedAO, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Occlusion radius in world units. Default 0.5; clamped to [0, 1e30]; 0 gives no occlusion. */
  vtkSetClampMacro(Radius, double, 0.0, 1e30);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /** Occlusion rays per pixel. Default 64; clamped to [1, 65536]. Noise falls as 1/sqrt(rays). */
  vtkSetClampMacro(RaysPerPixel, int, 1, 1 << 16);
  vtkGetMacro(RaysPerPixel, int);
  ///@}

  ///@{
  /** Seed of the per-pixel random sequences. Default 1; equal seeds give identical images. */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

protected:
  vtkPostFXTracedAO();
  ~vtkPostFXTracedAO() override;

  /** The output's whole extent: width x height pixels of float scalars, unit spacing. */
  static void SetOutputImageInformation(vtkInformation* outInfo, int width, int height);

  /** The output's arrays as raw pointers, which the tracing threads write, and its size. */
  struct OcclusionImage
  {
    float* Occlusion;
    unsigned char* Covered;
    int Width;
    int Height;
  };

  ///@{
  /**
   * Allocates the output, at its whole extent or at width x height from
   * (0, 0): point data "Occlusion" (float, the scalars) and "Covered"
   * (unsigned char), both 0 until traced.
   */
  static OcclusionImage AllocateOutput(vtkInformationVector* outputVector);
  static OcclusionImage AllocateOutput(vtkImageData* output, int width, int height);
  ///@}

  /**
   * Calls trace(pixel) for every pixel of a width x height image: rows in
   * chunks of rowsPerChunk, the pixels of a chunk in parallel (vtkSMPTools).
   * Between chunks, on the calling thread, progress is reported and
   * AbortExecute honoured (rows not traced are left as they are).
   */
  void TraceRows(
    int width, int height, int rowsPerChunk, const std::function<void(vtkIdType)>& trace);

  double Radius = 0.5;
  int RaysPerPixel = 64;
  unsigned int Seed = 1;

private:
  vtkPostFXTracedAO(const vtkPostFXTracedAO&) = delete;
  void operator=(const vtkPostFXTracedAO&) = delete;
};

#endif
