#include "vtkPostFXGBufferPass.h"

#include "vtkCamera.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLState.h"
#include "vtkPostFXGBufferFromDepthStage.h"
#include "vtkPostFXGBufferMeshCapture.h"
#include "vtkPostFXGBufferPeel.h"
#include "vtkPostFXGBufferTargets.h"
#include "vtkPostFXGBufferVolumeCapture.h"
#include "vtkPostFXMath.h"
#include "vtkPostFXOpenGL.h"
#include "vtkProp.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <array>
#include <functional>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkPostFXGBufferPass);
vtkCxxSetObjectMacro(vtkPostFXGBufferPass, DelegatePass, vtkRenderPass);

namespace
{
// True when another render pass also shapes this prop's shader (e.g.
// vtkDualDepthPeelingPass during the translucent step): its shader writes its
// own color outputs, which the geometry writes would overwrite.
bool SharedWithOtherPasses(vtkProp* prop)
{
  vtkInformation* info = prop ? prop->GetPropertyKeys() : nullptr;
  vtkInformationObjectBaseVectorKey* key = vtkOpenGLRenderPass::RenderPasses();
  if (!info || !info->Has(key))
  {
    return false;
  }
  for (int i = 0; i < info->Length(key); ++i)
  {
    if (!vtkPostFXGBufferPass::SafeDownCast(info->Get(key, i)))
    {
      return true;
    }
  }
  return false;
}
}

//------------------------------------------------------------------------------
vtkPostFXGBufferPass::vtkPostFXGBufferPass()
  : Targets(new vtkPostFXGBufferTargets)
  , MeshCapture(new vtkPostFXGBufferMeshCapture)
  , VolumeCapture(new vtkPostFXGBufferVolumeCapture)
  , FromDepthStage(new vtkPostFXGBufferFromDepthStage)
  , Peel(new vtkPostFXGBufferPeel)
{
}

//------------------------------------------------------------------------------
vtkPostFXGBufferPass::~vtkPostFXGBufferPass()
{
  this->SetDelegatePass(nullptr);
  if (this->Targets->HoldsGraphicsResources() || this->Peel->HoldsGraphicsResources())
  {
    vtkErrorMacro("vtkPostFXGBufferPass destroyed before ReleaseGraphicsResources() was called.");
  }
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "DelegatePass: " << (this->DelegatePass ? this->DelegatePass->GetClassName() : "(none)")
     << "\n";
  os << indent << "Inputs: " << GetInputsAsString(this->Inputs) << "\n";
  os << indent << "VolumeOpacityThreshold: " << this->VolumeOpacityThreshold << "\n";
  os << indent << "VolumeOcclusionSampling: " << this->VolumeOcclusionRays << " rays, "
     << this->VolumeOcclusionSteps << " steps, radius " << this->VolumeOcclusionRadius << "\n";
  os << indent
     << "ReconstructGeometryFromDepth: " << (this->ReconstructGeometryFromDepth ? "on" : "off")
     << "\n";
  os << indent << "Size: " << this->Targets->GetSize()[0] << " x " << this->Targets->GetSize()[1]
     << "\n";
  os << indent << "Valid: " << (this->Valid ? "yes" : "no") << "\n";
}

//------------------------------------------------------------------------------
namespace
{
int NormalizedInputs(int inputs)
{
  // Positions are rebuilt from the view depth: normals alone are of no use,
  // and neither is a second layer.
  using G = vtkPostFXGBufferPass;
  const int implyViewDepth = G::Normals | G::SecondViewDepth | G::VolumeOcclusion;
  const int known = G::Color | G::ViewDepth | implyViewDepth;
  return G::Color | (inputs & known) | ((inputs & implyViewDepth) ? G::ViewDepth : 0);
}
}

//------------------------------------------------------------------------------
const char* vtkPostFXGBufferPass::GetInputsAsString(int inputs)
{
  // Every normalized set's name, built once: one per subset of the five bits.
  static const std::array<std::string, 32> names = [] {
    const std::pair<int, const char*> bits[] = { { Color, "Color" }, { Normals, "Normals" },
      { ViewDepth, "ViewDepth" }, { SecondViewDepth, "SecondViewDepth" },
      { VolumeOcclusion, "VolumeOcclusion" } };
    std::array<std::string, 32> all;
    for (int set = 0; set < 32; ++set)
    {
      for (const auto& bit : bits)
      {
        if (set & bit.first)
        {
          all[set] += (all[set].empty() ? "" : " | ") + std::string(bit.second);
        }
      }
    }
    return all;
  }();
  return names[NormalizedInputs(inputs)].c_str();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXGBufferPass::GetVolumeOcclusionTexture()
{
  return this->Targets->GetVolumeOcclusionTexture();
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPass::SetVolumeOcclusionSampling(int rays, int steps, double radius)
{
  rays = std::min(std::max(rays, 1), 64);
  steps = std::min(std::max(steps, 1), 64);
  radius = radius > 0.0 ? std::min(radius, 1e30) : 0.0; // NaN: 0
  if (rays != this->VolumeOcclusionRays || steps != this->VolumeOcclusionSteps ||
    radius != this->VolumeOcclusionRadius)
  {
    this->VolumeOcclusionRays = rays;
    this->VolumeOcclusionSteps = steps;
    this->VolumeOcclusionRadius = radius;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPass::SetInputs(int inputs)
{
  inputs = NormalizedInputs(inputs);
  if (inputs == this->Inputs)
  {
    return;
  }
  // The mapper shaders write the geometry targets: rebuild them for the new set.
  if ((inputs & Geometry) != (this->Inputs & Geometry))
  {
    this->ShaderStageTime.Modified();
  }
  this->Inputs = inputs;
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkPostFXGBufferPass::GetDelegateDepthFormat(vtkRenderWindow* window, bool dualDepthPeeling)
{
  // The depth format must equal that of the depth copies VTK's passes blit
  // from the bound framebuffer (a blit between formats fails with
  // GL_INVALID_OPERATION, and what they draw vanishes). vtkDualDepthPeelingPass
  // copies into DEPTH_COMPONENT32F. vtkOpenGLGPUVolumeRayCastMapper (VTK 9.1
  // to 9.3 alike) copies into DEPTH24_STENCIL8 when the window is stencil
  // capable (ParaView's are), else into DEPTH_COMPONENT32, which also resolves
  // window depth near 1 256 times finer than float.
  if (dualDepthPeeling)
  {
    return vtkTextureObject::Float32;
  }
  return window && window->GetStencilCapable() ? vtkTextureObject::Fixed24
                                               : vtkTextureObject::Fixed32;
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPass::SetReconstructGeometryFromDepth(bool reconstruct)
{
  if (reconstruct == this->ReconstructGeometryFromDepth)
  {
    return;
  }
  // The mapper shaders write the geometry in one mode only: rebuild them.
  this->ShaderStageTime.Modified();
  this->ReconstructGeometryFromDepth = reconstruct;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPass::GetTargetRegion(const vtkRenderState* s, int region[4])
{
  region[0] = region[1] = region[2] = region[3] = 0;
  vtkOpenGLFramebufferObject* fbo = vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer());
  if (fbo)
  {
    fbo->GetLastSize(region[2], region[3]);
  }
  else
  {
    s->GetRenderer()->GetTiledSizeAndOrigin(region + 2, region + 3, region, region + 1);
  }
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPass::AllocateTargets(vtkOpenGLRenderWindow* renWin, int width, int height)
{
  const int depthFormat = GetDelegateDepthFormat(renWin, this->DelegateUsesDualDepthPeeling());
  const bool resized = this->Targets->Allocate(renWin, width, height, depthFormat,
    this->CapturesNormals(), this->CapturesGeometry(), this->CapturesVolumeOcclusion());
  this->Peel->Allocate(renWin, width, height, depthFormat, this->CapturesSecondLayer(), resized);
}

//------------------------------------------------------------------------------
namespace
{
// Closes the G-buffer's geometry targets, then renders its delegate: put in
// front of vtkDualDepthPeelingPass, whose final full-screen blend into the
// G-buffer would otherwise also write into the normal and view-depth targets
// the last opaque mapper left open.
class CloseGeometryTargetsPass : public vtkRenderPass
{
public:
  static CloseGeometryTargetsPass* New();
  vtkTypeMacro(CloseGeometryTargetsPass, vtkRenderPass);
  vtkSmartPointer<vtkRenderPass> Delegate;
  std::function<void()> Close;
  void Render(const vtkRenderState* s) override
  {
    this->Close();
    this->Delegate->Render(s);
    this->NumberOfRenderedProps = this->Delegate->GetNumberOfRenderedProps();
  }
  void ReleaseGraphicsResources(vtkWindow* w) override
  {
    this->Delegate->ReleaseGraphicsResources(w);
  }
};
vtkStandardNewMacro(CloseGeometryTargetsPass);
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPass::RenderDelegate(const vtkRenderState* s)
{
  vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  if (!this->WritesGeometryFromMappers() || !this->DelegateUsesDualDepthPeeling())
  {
    this->DelegatePass->Render(s);
    return;
  }
  vtkNew<CloseGeometryTargetsPass> closer;
  closer->Delegate = steps->GetTranslucentPass();
  closer->Close = [this]() { this->Targets->Activate(false); };
  steps->SetTranslucentPass(closer);
  steps->Render(s);
  steps->SetTranslucentPass(closer->Delegate);
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferPass::DelegateUsesDualDepthPeeling() const
{
  vtkRenderStepsPass* steps = vtkRenderStepsPass::SafeDownCast(this->DelegatePass);
  return steps && vtkDualDepthPeelingPass::SafeDownCast(steps->GetTranslucentPass());
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPass::Render(const vtkRenderState* s)
{
  this->Capture(s, false);
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPass::Capture(const vtkRenderState* s, bool keepPeel)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  this->Valid = false;

  if (!this->DelegatePass)
  {
    vtkWarningMacro("No delegate pass set: nothing to capture.");
    return;
  }

  vtkOpenGLRenderer* ren = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLRenderWindow* renWin =
    ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!renWin)
  {
    vtkErrorMacro("vtkPostFXGBufferPass needs a vtkOpenGLRenderer in an OpenGL render window.");
    return;
  }

  int region[4];
  GetTargetRegion(s, region);
  if (region[2] < 1 || region[3] < 1)
  {
    return; // a zero-size viewport shows nothing: nothing to capture
  }

  this->AllocateTargets(renWin, region[2], region[3]);
  vtkCamera* camera = ren->GetActiveCamera();
  const vtkPostFXMath::Projection projection = vtkPostFXMath::ProjectionFromMatrix(
    camera->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1));
  this->Targets->SetProjection(projection.Parallel, projection.DepthA, projection.DepthB);
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLFramebufferObject* fbo = this->Targets->GetFrameBuffer();

  ostate->PushFramebufferBindings();
  fbo->Bind();
  this->Targets->Attach();
  // Keeps the FBO's LastSize (what nested passes and VTK's camera pass read)
  // in step with the viewport; a no-op for textures already of this size.
  fbo->Resize(region[2], region[3]);

  if (!fbo->CheckFrameBufferStatus(GL_FRAMEBUFFER))
  {
    vtkErrorMacro("The G-buffer framebuffer is incomplete (float render targets unsupported?).");
    ostate->PopFramebufferBindings();
    return;
  }

  // Start from a known state even if the delegate does not clear.
  this->Targets->Clear(region[2], region[3]);
  // The delegate's own clear (the background) must only touch the color:
  // normal-writing mappers switch to two draw buffers in SetShaderParameters.
  this->Targets->Activate(false);

  // The delegate renders into this FBO: a state carrying it makes VTK's camera
  // pass use the FBO's size and origin instead of the window viewport's.
  vtkRenderState fboState(ren);
  fboState.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
  fboState.SetFrameBuffer(fbo);

  if (this->WritesGeometryFromMappers())
  {
    this->PreRender(&fboState);
  }
  if (this->CapturesSecondLayer())
  {
    this->Peel->GetSecondViewDepthTexture()->Activate(); // read by no one: see SetShaderParameters
  }
  this->RenderDelegate(&fboState);
  this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
  if (this->CapturesSecondLayer())
  {
    this->Peel->GetSecondViewDepthTexture()->Deactivate();
    // Hardware picking draws ids, not geometry; a reader that reuses its
    // result does not need a new layer (the texture keeps the last one).
    if (!ren->GetSelector())
    {
      this->Peel->Render(&fboState, *this->Targets, keepPeel);
    }
  }
  if (this->WritesGeometryFromMappers())
  {
    this->PostRender(&fboState);
  }
  else if (this->CapturesGeometry())
  {
    this->FromDepthStage->Draw(ren, renWin, *this->Targets, this);
  }

  this->Targets->Activate(false);
  ostate->PopFramebufferBindings();
  this->Valid = true;
  ++this->NumberOfCaptures;
  vtkOpenGLCheckErrorMacro("failed after capturing the G-buffer");
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferPass::ReadViewDepth(vtkImageData* image)
{
  return this->Valid &&
    this->Targets->ReadDepthCodes(this->Targets->GetViewDepthTexture(), "ViewDepth", image);
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferPass::ReadSecondViewDepth(vtkImageData* image)
{
  return this->Valid &&
    this->Targets->ReadDepthCodes(
      this->Peel->GetSecondViewDepthTexture(), "SecondViewDepth", image);
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXGBufferPass::GetColorTexture()
{
  return this->Targets->GetColorTexture();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXGBufferPass::GetNormalTexture()
{
  return this->Targets->GetNormalTexture();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXGBufferPass::GetViewDepthTexture()
{
  return this->Targets->GetViewDepthTexture();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXGBufferPass::GetDepthTexture()
{
  return this->Targets->GetDepthTexture();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXGBufferPass::GetSecondViewDepthTexture()
{
  return this->Peel->GetSecondViewDepthTexture();
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPass::GetSize(int size[2]) const
{
  size[0] = this->Targets->GetSize()[0];
  size[1] = this->Targets->GetSize()[1];
}

//------------------------------------------------------------------------------
vtkPostFXStatistics vtkPostFXGBufferPass::GetStatistics()
{
  vtkPostFXStatistics statistics;
  statistics.Captures = this->NumberOfCaptures;
  statistics.TargetCreations =
    this->Targets->GetNumberOfCreations() + this->Peel->GetNumberOfCreations();
  statistics.TargetResizes = this->Targets->GetNumberOfResizes();
  statistics.Peels = this->Peel->GetNumberOfPeels();
  return statistics;
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferPass::PreReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!this->WritesGeometryFromMappers() || SharedWithOtherPasses(prop))
  {
    return true;
  }
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    this->MeshCapture->PreReplaceShaderValues(fragmentShader, this->CapturesSecondLayer());
  }
  else if (vtkPostFXGBufferVolumeCapture::IsVolumeMapper(mapper))
  {
    this->VolumeCapture->PreReplaceShaderValues(fragmentShader, mapper);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferPass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if (!this->WritesGeometryFromMappers())
  {
    return true;
  }
  if (vtkPostFXGBufferVolumeCapture::IsVolumeMapper(mapper))
  {
    this->VolumeCapture->PostReplaceShaderValues(
      fragmentShader, this->CapturesNormals(), this->CapturesVolumeOcclusion(), this);
  }
  else if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    this->MeshCapture->PostReplaceShaderValues(
      fragmentShader, this->CapturesNormals(), this->CapturesVolumeOcclusion());
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  // Other passes (translucency, VTK's own FBOs) may draw with our key set:
  // only touch draw buffers while our FBO is the one being drawn into.
  if (!this->WritesGeometryFromMappers() || !this->Targets->IsBoundForDrawing() || !program)
  {
    return true;
  }
  const bool volume = vtkPostFXGBufferVolumeCapture::IsVolumeMapper(mapper);
  if (this->MeshCapture->SetShaderParameters(
        program, volume, *this->Targets, this->Peel->IsPeeling()))
  {
    this->Peel->SetShaderParameters(program, *this->Targets);
    if (volume)
    {
      vtkPostFXGBufferVolumeCapture::SetShaderParameters(program, this->VolumeOpacityThreshold,
        this->VolumeOcclusionRays, this->VolumeOcclusionSteps, this->VolumeOcclusionRadius);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  this->FromDepthStage->ReleaseGraphicsResources(w);
  this->Peel->ReleaseGraphicsResources(w);
  this->Targets->ReleaseGraphicsResources(w);
  this->Valid = false;
}
