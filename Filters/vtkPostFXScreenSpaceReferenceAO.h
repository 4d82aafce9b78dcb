/**
 * @class   vtkPostFXScreenSpaceReferenceAO
 * @brief   The screen-space limit: ray-traced AO of what a G-buffer holds.
 *
 * The same AO definition as vtkPostFXReferenceAO,
 *
 *   AO(p) = (1/pi) * integral over the hemisphere about n of V_R(p, w) (n . w) dw,
 *
 * with binary visibility V_R within Radius and RaysPerPixel cosine-distributed
 * rays (the same estimator, random sequences and ray offset), but integrated
 * over the scene a single-layer G-buffer describes instead of the real one:
 * for every pixel, its view depth and its view-space normal. That is the best
 * any screen-space AO method reading one depth layer can do; its error against
 * vtkPostFXReferenceAO is the share of a method's error that no screen-space
 * method can remove (hidden geometry, what lies outside the image), and a
 * method's error beyond it is its own (docs/algorithms.md, "The screen-space
 * limit").
 *
 * The G-buffer's scene. Each pixel with a depth is a small planar patch: the
 * part of the pixel's tangent plane (through its view position, normal to its
 * normal) that the pixel's footprint covers, i.e. the quad where the four rays
 * through the pixel's corners meet that plane (two triangles). Corners where
 * the plane is seen at a grazing angle are clamped to 8 pixel footprints from
 * the centre; pixels without a normal get a patch facing the camera. The
 * patches of a smooth surface meet at the pixel edges to first order. Behind
 * each patch the scene is solid for Thickness along the pixel's rays (a
 * prism: the patch, its copy Thickness deeper, and four sides). What a single
 * depth layer does not say is what lies behind it: Thickness 0 (the default)
 * assumes nothing (only what the G-buffer saw occludes); VTK_DOUBLE_MAX
 * makes the depth buffer a height field, solid behind every visible surface,
 * as horizon-based methods assume. Nothing outside the image is known. (Thick
 * prisms make Embree's BVH slow: 13x the time of thickness 0 at 128x96.)
 * Occlusion rays start at the pixel's view position, lifted off its patch as
 * vtkPostFXReferenceAO lifts its rays, so a ray never hits its own patch.
 *
 * Input (port 0): a vtkImageData of the G-buffer's size, pixel (i, j) =
 * column i, row j from the bottom, with point arrays
 * - "ViewDepth" (1 component): the distance in front of the camera, 0 where
 *   nothing was drawn (what vtkPostFXGBufferPass::ReadViewDepth gives);
 * - "Normals" (3 components): the view-space unit normal, (0, 0, 0) where
 *   unknown (the G-buffer's normal target).
 * - "SecondViewDepth" (1 component, optional): the distance in front of the
 *   camera of the second surface along the pixel's ray (what
 *   vtkPostFXGBufferPass::ReadSecondViewDepth gives), 0 where there is none.
 *   Where it is given, the pixel's prism reaches back to it instead of
 *   Thickness: the limit of a method that reads two depth layers.
 * The camera (SetCamera) gives the projection, at the image's aspect ratio,
 * exactly as the renderer used it; ViewDepth and the positions are in view
 * space, whose units are the world's (VTK's view transform is rigid).
 *
 * Output: as vtkPostFXReferenceAO's: "Occlusion" (float, the scalars) and
 * "Covered" (unsigned char: a depth and a normal were known).
 */
#ifndef vtkPostFXScreenSpaceReferenceAO_h
#define vtkPostFXScreenSpaceReferenceAO_h

#include "PostFXFiltersModule.h" // For export macro
#include "vtkPostFXTracedAO.h"

class vtkCamera;

class POSTFXFILTERS_EXPORT vtkPostFXScreenSpaceReferenceAO : public vtkPostFXTracedAO
{
public:
  static vtkPostFXScreenSpaceReferenceAO* New();
  vtkTypeMacro(vtkPostFXScreenSpaceReferenceAO, vtkPostFXTracedAO);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The camera the G-buffer was rendered with. Default none (an error). */
  virtual void SetCamera(vtkCamera* camera);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /**
   * How far behind each visible surface the scene is taken to be solid, in
   * world units. Default 0: only the visible surfaces; VTK_DOUBLE_MAX: a
   * height field (solid all the way back). Clamped to [0, VTK_DOUBLE_MAX].
   */
  vtkSetClampMacro(Thickness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Thickness, double);
  ///@}

  /** Includes the camera's. */
  vtkMTimeType GetMTime() override;

protected:
  vtkPostFXScreenSpaceReferenceAO();
  ~vtkPostFXScreenSpaceReferenceAO() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkCamera* Camera = nullptr;
  double Thickness = 0.0;

private:
  vtkPostFXScreenSpaceReferenceAO(const vtkPostFXScreenSpaceReferenceAO&) = delete;
  void operator=(const vtkPostFXScreenSpaceReferenceAO&) = delete;
};

#endif
