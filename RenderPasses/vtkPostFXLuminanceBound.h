/**
 * @class   vtkPostFXLuminanceBound
 * @brief   Internal: an upper bound, from the CPU, of the brightest pixel a frame can have.
 *
 * Bloom has nothing to do when no pixel is above its threshold. Before any
 * GPU test, the lights, the materials and the background bound each pixel's
 * luminance (Rec. 709 weights, as the bloom shaders): per actor, VTK's
 * Phong model gives at most
 *
 *   ambient * A + (diffuse * D + specular * S) * L     (lighting on)
 *   ambient * A + diffuse * D                          (lighting off)
 *
 * with D the luminance of the diffuse color (at least 1 where scalars or 8-bit
 * textures may color it: those colors are at most 1), A the same for the
 * ambient color, S that of the specular color, and L the sum over switched-on
 * lights of intensity times the largest component of the light's colors (an
 * empty light list counts as VTK's automatic headlight). Blending, depth
 * peeling, FXAA and AO only average or darken, so the largest term over the
 * visible props and the background bounds the whole frame.
 *
 * Whatever the model does not cover makes the bound infinite (no claim):
 * volumes, PBR, custom shader code or replacements, float textures, composite
 * mappers with per-block attributes, positional lights whose attenuation can
 * exceed 1, textured or image-based backgrounds, and any prop other than
 * VTK's own actors, plain vtkActor2D and vtkTextActor (whose colors are drawn
 * at 8 bits, at most 1). The bound holds only for a delegate that draws the
 * render state's props and nothing else (DrawsOnlyProps). Not wrapped.
 */
#ifndef vtkPostFXLuminanceBound_h
#define vtkPostFXLuminanceBound_h

#include "PostFXRenderPassesModule.h" // For export macro

class vtkProp;
class vtkRenderPass;
class vtkRenderer;

class POSTFXRENDERPASSES_EXPORT vtkPostFXLuminanceBound
{
public:
  /**
   * The largest luminance any pixel of `renderer`'s frame can have with the
   * `count` props of `props` visible (those whose visibility is off are
   * skipped), or +infinity where the model above does not apply.
   */
  static double Compute(vtkRenderer* renderer, vtkProp** props, int count);

  /**
   * Whether `pass` draws the render state's props and nothing else: a
   * vtkRenderStepsPass (or subclass) with VTK's own steps, possibly under
   * vtkCameraPass. Any other pass may draw what no prop describes
   * (vtkPostFXPass knows that its AO only darkens).
   */
  static bool DrawsOnlyProps(vtkRenderPass* pass);

  /**
   * The same luminance weights as the bloom shaders, of the color with
   * negative components taken as 0 (the shaders clamp them before the test).
   */
  static double Luminance(const double rgb[3]);
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXLuminanceBound.h
