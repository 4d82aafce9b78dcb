/**
 * @class   vtkPostFXFrame
 * @brief   What the stages of one frame share, computed once per frame.
 *
 * The renderer, its OpenGL window, the region of the framebuffer the frame
 * covers, the camera's view and projection and the captured scene (a G-buffer). Passed
 * to every stage, and to vtkPostFXEffectPass::RenderEffect, so that no stage
 * recomputes them. Not wrapped.
 */
#ifndef vtkPostFXFrame_h
#define vtkPostFXFrame_h

#include "PostFXRenderPassesModule.h" // For export macro
#include "vtkPostFXMath.h"            // For vtkPostFXMath::Projection

class vtkOpenGLRenderWindow;
class vtkPostFXGBufferPass;
class vtkProp;
class vtkRenderState;
class vtkRenderer;

struct POSTFXRENDERPASSES_EXPORT vtkPostFXFrame
{
  const vtkRenderState* State = nullptr;
  vtkRenderer* Renderer = nullptr;
  vtkOpenGLRenderWindow* Window = nullptr;
  int Region[4] = { 0, 0, 0, 0 }; // x, y, width, height (vtkPostFXGBufferPass::GetTargetRegion)
  vtkPostFXMath::Projection Projection;
  double WorldToView[16] = {};           // the camera's view transform, row-major
  bool AnySurfaceForAO = false;          // a visible prop puts a surface into the G-buffer
  vtkPostFXGBufferPass* Scene = nullptr; // the capture, once made

  /** The frame of render state `s` (Window is null if it is no OpenGL window). */
  static vtkPostFXFrame Begin(const vtkRenderState* s);
  bool IsEmpty() const { return this->Region[2] < 1 || this->Region[3] < 1; }

  /**
   * Whether the prop puts a surface into the G-buffer: opaque geometry, or a
   * volume whose blend mode has a first surface along the ray (composite or
   * isosurface). Translucent polygons and MIP-like volumes do not.
   */
  static bool HasSurfaceForAO(vtkProp* prop);
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXFrame.h
