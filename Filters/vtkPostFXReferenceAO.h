/**
 * @class   vtkPostFXReferenceAO
 * @brief   Ray-traced ambient occlusion of a renderer's scene: the reference for SSAO.
 *
 * For every pixel of the renderer's camera view, the first surface hit by the
 * primary ray through the pixel centre is the visible point p, with the
 * geometric (triangle) normal n turned to face the viewer. Its occlusion is
 *
 *   AO(p) = (1/pi) * integral over the hemisphere about n of V_R(p, w) (n . w) dw
 *
 * where V_R is 1 when the ray from p in direction w hits geometry within
 * Radius (binary visibility, no falloff), else 0. It is estimated with
 * RaysPerPixel cosine-distributed rays, so AO ~ hits / rays; see
 * docs/algorithms.md for the estimator, its variance and the closed forms the
 * tests check it against.
 *
 * The scene is every visible vtkActor (including the parts of assemblies) whose
 * mapper is a vtkPolyDataMapper: its polygons and triangle strips, in world
 * coordinates; lines and vertices are ignored. Actors with a property opacity
 * below 1 are left out entirely: translucent geometry neither occludes nor is
 * occluded (the SSAO pass sees no depth from it either). The camera is the
 * renderer's active camera; rays are built from its composite projection
 * matrix, so perspective, parallel and off-axis cameras, and the clipping
 * range, behave as on the GPU. The renderer must already have an active camera
 * (set one, or let a Render() create it): the filter does not create one,
 * since vtkRenderer::GetActiveCamera() would also reset it to the scene.
 *
 * Output: a vtkImageData of ImageSize pixels, pixel (i, j) = column i, row j
 * counted from the bottom (as OpenGL reads back, and as
 * vtkPostFXSSAOPass::ReadOcclusion returns), with point data
 * - "Occlusion" (the scalars, float): AO in [0, 1], 0 where no surface is hit;
 * - "Covered" (unsigned char): 1 where the primary ray hit a surface.
 *
 * Results depend only on the scene and the settings: each pixel draws from its
 * own random sequence, seeded from (Seed, pixel index), so they are identical
 * for any number of threads. Tracing uses Embree 3. The image is traced in
 * chunks of 16 rows, the pixels of a chunk in parallel with vtkSMPTools;
 * between chunks, on the calling thread, progress is reported and
 * AbortExecute is honoured (rows not yet traced stay 0 and uncovered).
 *
 * The filter re-executes when it, the renderer, its list of props, the
 * camera, an actor, a mapper or the pipeline upstream of a mapper changes.
 */
#ifndef vtkPostFXReferenceAO_h
#define vtkPostFXReferenceAO_h

#include "PostFXFiltersModule.h" // For export macro
#include "vtkPostFXTracedAO.h"

class vtkRenderer;

class POSTFXFILTERS_EXPORT vtkPostFXReferenceAO : public vtkPostFXTracedAO
{
public:
  static vtkPostFXReferenceAO* New();
  vtkTypeMacro(vtkPostFXReferenceAO, vtkPostFXTracedAO);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The renderer whose actors and active camera are traced. Default none (an error). */
  virtual void SetRenderer(vtkRenderer* renderer);
  vtkGetObjectMacro(Renderer, vtkRenderer);
  ///@}

  ///@{
  /**
   * Output size in pixels. Default 0x0: the renderer's tiled viewport size
   * (which needs a render window). Otherwise both must be positive.
   */
  vtkSetVector2Macro(ImageSize, int);
  vtkGetVector2Macro(ImageSize, int);
  ///@}

  /** Includes the renderer, its props, camera, actors, mappers and their inputs. */
  vtkMTimeType GetMTime() override;

protected:
  vtkPostFXReferenceAO();
  ~vtkPostFXReferenceAO() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkRenderer* Renderer = nullptr;
  int ImageSize[2] = { 0, 0 };

private:
  vtkPostFXReferenceAO(const vtkPostFXReferenceAO&) = delete;
  void operator=(const vtkPostFXReferenceAO&) = delete;

  // The output size, or false (with an error) when the settings cannot give one.
  bool ResolveImageSize(int size[2]);
};

#endif
