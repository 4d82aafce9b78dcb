/**
 * @class   vtkPostFXGBufferFromDepthStage
 * @brief   Internal: the G-buffer's geometry rebuilt from the window depth (one full-screen pass).
 *
 * For vtkPostFXGBufferPass::ReconstructGeometryFromDepth: the delegate was
 * drawn unmodified, and this stage writes the view depth (the inverted
 * projection of the window depth) and the normals (from the screen-space
 * position differences) with vtkPostFXGBufferFromDepthFS.glsl. Not
 * installed, not wrapped.
 */
#ifndef vtkPostFXGBufferFromDepthStage_h
#define vtkPostFXGBufferFromDepthStage_h

#include <memory> // For std::unique_ptr

class vtkObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLRenderer;
class vtkPostFXGBufferTargets;
class vtkPostFXQuad;
class vtkWindow;

class vtkPostFXGBufferFromDepthStage
{
public:
  vtkPostFXGBufferFromDepthStage();
  ~vtkPostFXGBufferFromDepthStage();

  /**
   * Write the geometry targets of `targets` (bound) from their depth, for
   * the camera of `ren`; a compile error is reported through `owner` and
   * leaves the geometry cleared.
   */
  void Draw(vtkOpenGLRenderer* ren, vtkOpenGLRenderWindow* renWin,
    vtkPostFXGBufferTargets& targets, vtkObject* owner);

  void ReleaseGraphicsResources(vtkWindow* w);

private:
  std::unique_ptr<vtkPostFXQuad> Quad;

  vtkPostFXGBufferFromDepthStage(const vtkPostFXGBufferFromDepthStage&) = delete;
  void operator=(const vtkPostFXGBufferFromDepthStage&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXGBufferFromDepthStage.h
