/**
 * @class   vtkPostFXGBufferMeshCapture
 * @brief   Internal: the G-buffer's normal and view-depth outputs of VTK's polydata mapper shaders.
 *
 * The mapper side of the capture, through the vtkOpenGLRenderPass hooks of
 * vtkPostFXGBufferPass: puts the geometry writes (vtkPostFXGBufferMeshFS.glsl)
 * after the polydata mapper's lighting, the peel's discard
 * (vtkPostFXGBufferPeelFS.glsl) before its clipping where the second layer
 * is captured, and at each draw opens the geometry targets of a shader that
 * writes them, with the frame's projection terms. Volumes have their own
 * shader code (vtkPostFXGBufferVolumeCapture) and share the draw part.
 * Not installed, not wrapped.
 */
#ifndef vtkPostFXGBufferMeshCapture_h
#define vtkPostFXGBufferMeshCapture_h

#include <string> // For std::string

class vtkPostFXGBufferTargets;
class vtkShaderProgram;

class vtkPostFXGBufferMeshCapture
{
public:
  vtkPostFXGBufferMeshCapture();
  ~vtkPostFXGBufferMeshCapture();

  /**
   * Mark where the geometry (and, with `secondLayer`, the peel) code goes in
   * a polydata mapper's fragment shader, before the mapper fills in its
   * tags; a shader marked already is left alone.
   */
  void PreReplaceShaderValues(std::string& fragmentShader, bool secondLayer);

  /**
   * Put the geometry code in place of the marks, once the mapper has declared
   * its variables; `normals`, `volumeOcclusion`: those targets are captured
   * (a mesh writes "none" into the latter). A shader without the marks is
   * left alone.
   */
  void PostReplaceShaderValues(std::string& fragmentShader, bool normals, bool volumeOcclusion);

  /**
   * Open the draw buffers of a draw with `program` into `targets` (bound):
   * the geometry targets where the shader writes them (`volume`: drawn by a
   * volume mapper), the view depth alone while `peeling`. Returns whether it
   * writes the geometry.
   */
  bool SetShaderParameters(
    vtkShaderProgram* program, bool volume, vtkPostFXGBufferTargets& targets, bool peeling);

private:
  vtkPostFXGBufferMeshCapture(const vtkPostFXGBufferMeshCapture&) = delete;
  void operator=(const vtkPostFXGBufferMeshCapture&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXGBufferMeshCapture.h
