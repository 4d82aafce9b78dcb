#include "vtkPostFXGBufferMeshCapture.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPostFXGBufferTargets.h"
#include "vtkPostFXOpenGL.h"
#include "vtkShaderProgram.h"

#include "vtkPostFXGBufferDepthCodeFS.h"
#include "vtkPostFXGBufferMeshFS.h"
#include "vtkPostFXGBufferPeelFS.h"

namespace
{
// Inserted after the mapper's lighting code by PreReplaceShaderValues, filled
// in by PostReplaceShaderValues once the mapper has declared its variables.
const char* const GBufferTag = "//PostFX::GBuffer::Impl";
// Inserted before the mapper's clipping (early in main, before any lighting)
// where the second layer is captured; filled in by PostReplaceShaderValues.
const char* const PeelTag = "//PostFX::GBuffer::Peel";
}

//------------------------------------------------------------------------------
vtkPostFXGBufferMeshCapture::vtkPostFXGBufferMeshCapture() = default;

//------------------------------------------------------------------------------
vtkPostFXGBufferMeshCapture::~vtkPostFXGBufferMeshCapture() = default;

//------------------------------------------------------------------------------
void vtkPostFXGBufferMeshCapture::PreReplaceShaderValues(
  std::string& fragmentShader, bool secondLayer)
{
  if (fragmentShader.find(GBufferTag) != std::string::npos)
  {
    return;
  }
  // After lighting, where the mapper has its final view-space normal.
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::Light::Impl",
    std::string("//VTK::Light::Impl\n  ") + GBufferTag + "\n", false);
  if (secondLayer)
  {
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::Clip::Impl",
      std::string(PeelTag) + "\n  //VTK::Clip::Impl", false);
  }
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferMeshCapture::PostReplaceShaderValues(
  std::string& fragmentShader, bool normals, bool volumeOcclusion)
{
  if (fragmentShader.find(GBufferTag) == std::string::npos)
  {
    return;
  }
  const bool hasPosition = fragmentShader.find("vertexVC") != std::string::npos;
  const bool hasNormal = fragmentShader.find("normalVCVSOutput") != std::string::npos;
  std::string code = vtkPostFXGBufferMeshFS;
  // Prefer the mapper's own (interpolated, possibly flipped) normal; fall back
  // to the triangle normal from screen-space derivatives of the position, or
  // to "unknown" without a position.
  vtkShaderProgram::Substitute(code, "POSTFX_NORMAL_EXPRESSION",
    hasNormal ? "normalVCVSOutput"
              : (hasPosition ? "cross(dFdx(vertexVC.xyz), dFdy(vertexVC.xyz))" : "vec3(0.0)"));
  vtkShaderProgram::Substitute(
    code, "POSTFX_POSITION_EXPRESSION", hasPosition ? "vertexVC.xyz" : "vec3(0.0, 0.0, -1.0)");
  vtkShaderProgram::Substitute(code, "POSTFX_FLIP_TO_VIEWER", hasNormal ? "false" : "true");
  const char* const depthExpression =
    hasPosition ? "-vertexVC.z" : "postfxViewDepthFromWindow(gl_FragCoord.z)";
  vtkShaderProgram::Substitute(code, "POSTFX_DEPTH_EXPRESSION", depthExpression);
  vtkShaderProgram::Substitute(code, "POSTFX_CAPTURE_NORMALS", normals ? "1" : "0");
  vtkShaderProgram::Substitute(code, "POSTFX_VOLUME_OCCLUSION_TARGET", volumeOcclusion ? "1" : "0");
  const bool peel = fragmentShader.find(PeelTag) != std::string::npos;
  if (peel)
  {
    std::string peelCode = vtkPostFXGBufferPeelFS;
    vtkShaderProgram::Substitute(peelCode, "POSTFX_DEPTH_EXPRESSION", depthExpression);
    vtkShaderProgram::Substitute(fragmentShader, PeelTag, peelCode, false);
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::Output::Dec",
    std::string("//VTK::Output::Dec\n") + vtkPostFXGBufferDepthCodeFS +
      (peel ? "uniform int postfxPeeling;\nuniform sampler2D postfxFirstLayer;\n" : ""),
    false);
  vtkShaderProgram::Substitute(fragmentShader, GBufferTag, code, false);
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferMeshCapture::SetShaderParameters(
  vtkShaderProgram* program, bool volume, vtkPostFXGBufferTargets& targets, bool peeling)
{
  // Shaders that write the geometry targets declare postfxParallel.
  // Translucent geometry is drawn without depth writes: it must not replace
  // the geometry of the opaque surface behind it either (AO is computed on
  // opaque surfaces and volumes). Volumes never write depth, and do write
  // their surface.
  unsigned char depthWrites = 1;
  targets.GetFrameBuffer()->GetContext()->GetState()->vtkglGetBooleanv(
    GL_DEPTH_WRITEMASK, &depthWrites);
  const bool writesGeometry =
    program->IsUniformUsed("postfxParallel") && (depthWrites != 0 || volume);
  targets.Activate(writesGeometry, peeling);
  if (writesGeometry)
  {
    targets.BlendGeometryTargets(volume);
    program->SetUniformi("postfxParallel", targets.IsParallel() ? 1 : 0);
    program->SetUniform2f("postfxDepthTerms", targets.GetDepthTerms());
  }
  return writesGeometry;
}
