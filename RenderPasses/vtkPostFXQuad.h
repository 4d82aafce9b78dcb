/**
 * @class   vtkPostFXQuad
 * @brief   Internal: one full-screen shader program of a PostFX pass.
 *
 * Wraps vtkOpenGLQuadHelper so that a pass keeps one member per shader step:
 * the program is built on first use and rebuilt only when its source changes
 * (a compile-time choice such as the AO method), never because a uniform did.
 * Also holds the few GL helpers every step shares. Not wrapped. Its header is
 * installed with the module's others (a NOWRAP class), so that effects built
 * outside the module can use it (the benchmark's PostFXFloorPass does), but
 * it is a detail of the passes, with no promise of a stable API.
 */
#ifndef vtkPostFXQuad_h
#define vtkPostFXQuad_h

#include "PostFXRenderPassesModule.h" // For export macro
#include "vtkPostFXMath.h"            // For vtkPostFXMath::Projection

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkOpenGLState;
class vtkRenderState;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class POSTFXRENDERPASSES_EXPORT vtkPostFXQuad
{
public:
  vtkPostFXQuad();
  ~vtkPostFXQuad();

  /**
   * Make the program for `fragmentSource` current (building it if needed) and
   * return it, or nullptr after reporting a compile error through `owner`.
   * The shared snippets are put in place of their tags:
   * `//PostFX::GBufferRead::Dec` (the G-buffer reading functions),
   * `//PostFX::AOHalfResolutionRead::Dec` (the half-resolution AO upsample),
   * `//PostFX::AORandomMap::Dec` (the seed's random vectors),
   * `//PostFX::GBufferDepthCode::Dec` (the view-depth code and window-depth inversion).
   */
  vtkShaderProgram* Use(
    vtkOpenGLRenderWindow* renWin, const char* fragmentSource, vtkObject* owner);

  /** Draw the full-screen quad with the current program. */
  void Draw();

  void ReleaseGraphicsResources(vtkWindow* w);

  /** How many times a program was built (a rebuild means a compile-time choice changed). */
  int GetNumberOfBuilds() const { return this->NumberOfBuilds; }

  /** Upload the uniforms declared by shaders/vtkPostFXGBufferReadFS.glsl. */
  static void SetGBufferUniforms(vtkShaderProgram* program, const vtkPostFXMath::Projection& p,
    vtkTextureObject* depth, const int size[2]);

  /**
   * Upload projection terms as GBufferRead's are packed: `scaleDepth` (P00, P11,
   * P22, P23), `center` and `parallel`, under the names given.
   */
  static void SetProjectionUniforms(vtkShaderProgram* program, const vtkPostFXMath::Projection& p,
    const char* scaleDepth, const char* center, const char* parallel);

  /**
   * Draw with the current program into `target` (a texture the size of the
   * G-buffer), through `fbo`; restores the caller's framebuffer and viewport.
   */
  void DrawInto(vtkOpenGLFramebufferObject* fbo, vtkTextureObject* target);

  /**
   * Draw with the current program into the draw buffers already set on the
   * bound framebuffer, over (0, 0, width, height), without blending, depth
   * test or scissor; restores those and the viewport.
   */
  void DrawWithoutTests(vtkOpenGLState* state, int width, int height);

  /**
   * Draw with the current program into the framebuffer the caller had bound,
   * over the region the pass covers for state `s` (see
   * vtkPostFXGBufferPass::GetTargetRegion), with depth written from the
   * shader (gl_FragDepth) unconditionally. It replaces the color there, or,
   * for a renderer on an upper layer (vtkRenderer::Transparent()), draws the
   * premultiplied captured color over the layers below.
   */
  void DrawOutput(const vtkRenderState* s);

  /**
   * A 16-bit float render target, linearly filtered, clamped at the edges:
   * R16F for 1 component, RGBA16F for 4.
   */
  static vtkTextureObject* NewTarget(
    vtkOpenGLRenderWindow* renWin, int width, int height, int components);

  /** A single-channel 16-bit float render target (NewTarget with 1 component). */
  static vtkTextureObject* NewScalarTarget(vtkOpenGLRenderWindow* renWin, int width, int height)
  {
    return NewTarget(renWin, width, height, 1);
  }

  /**
   * A 32-bit float render target, linearly filtered, clamped at the edges:
   * R32F for 1 component, RG32F for 2. For values a half float's 11 bits
   * cannot hold (view depth, a running average of many frames, occlusion
   * with the depth code beside it).
   */
  static vtkTextureObject* NewFloat32Target(
    vtkOpenGLRenderWindow* renWin, int width, int height, int components);

  /** A single-channel 32-bit float render target (NewFloat32Target with 1 component). */
  static vtkTextureObject* NewFloat32ScalarTarget(
    vtkOpenGLRenderWindow* renWin, int width, int height)
  {
    return NewFloat32Target(renWin, width, height, 1);
  }

  /**
   * Release a GL object's resources and delete it (a vtkTextureObject or
   * vtkOpenGLFramebufferObject the pass owns); the pointer becomes nullptr.
   */
  template <class T>
  static void ReleaseAndDelete(T*& object, vtkWindow* w)
  {
    if (object)
    {
      object->ReleaseGraphicsResources(w);
      object->Delete();
      object = nullptr;
    }
  }

private:
  static vtkTextureObject* NewFilteredTarget(vtkOpenGLRenderWindow* renWin, int width, int height,
    unsigned int internalFormat, unsigned int format, unsigned int type, int components);

  std::unique_ptr<vtkOpenGLQuadHelper> Helper;
  std::string Source;
  vtkOpenGLRenderWindow* Context = nullptr;
  int NumberOfBuilds = 0;

  vtkPostFXQuad(const vtkPostFXQuad&) = delete;
  void operator=(const vtkPostFXQuad&) = delete;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXQuad.h
