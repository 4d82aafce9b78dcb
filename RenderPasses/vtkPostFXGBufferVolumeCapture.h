/**
 * @class   vtkPostFXGBufferVolumeCapture
 * @brief   Internal: the G-buffer's geometry outputs of the GPU ray caster.
 *
 * Puts the surface capture into vtkOpenGLGPUVolumeRayCastMapper's fragment
 * shader through its ray-casting hooks (vtkPostFXGBufferVolumeRayFS.glsl in
 * the sample loop, vtkPostFXGBufferVolumeExitFS.glsl after the final color):
 * for composite and isosurface blending, the first point along each ray where
 * the accumulated opacity reaches the threshold, with the normal of the
 * scalar gradient there, and, with the VolumeOcclusion input, the volume's
 * own occlusion of that point (vtkPostFXGBufferVolumeOcclusionFS.glsl,
 * single-component volumes). Single-input volumes only. Not installed, not wrapped.
 */
#ifndef vtkPostFXGBufferVolumeCapture_h
#define vtkPostFXGBufferVolumeCapture_h

#include <string> // For std::string

class vtkAbstractMapper;
class vtkObject;
class vtkShaderProgram;

class vtkPostFXGBufferVolumeCapture
{
public:
  vtkPostFXGBufferVolumeCapture();
  ~vtkPostFXGBufferVolumeCapture();

  /** Whether `mapper` is the ray caster this class captures from. */
  static bool IsVolumeMapper(vtkAbstractMapper* mapper);

  /**
   * Put the capture into the ray caster's fragment shader, before the mapper
   * fills in its tags; false where the blend mode has no first surface or the
   * template lacks the hooks. A shader prepared already is left alone.
   */
  bool PreReplaceShaderValues(std::string& fragmentShader, vtkAbstractMapper* mapper);

  /**
   * Complete a prepared shader once the mapper has declared its variables
   * (`normals`, `volumeOcclusion`: those targets are captured), or take the
   * capture out of a multi-volume shader, warning once through `owner`. A
   * shader not prepared is left alone.
   */
  void PostReplaceShaderValues(
    std::string& fragmentShader, bool normals, bool volumeOcclusion, vtkObject* owner);

  /**
   * The capture's uniforms, for a ray-caster shader that writes the geometry:
   * the threshold, and the volume occlusion's rays, steps and radius.
   */
  static void SetShaderParameters(
    vtkShaderProgram* program, double opacityThreshold, int rays, int steps, double radius);

private:
  bool WarnedMultiVolume = false;

  vtkPostFXGBufferVolumeCapture(const vtkPostFXGBufferVolumeCapture&) = delete;
  void operator=(const vtkPostFXGBufferVolumeCapture&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXGBufferVolumeCapture.h
