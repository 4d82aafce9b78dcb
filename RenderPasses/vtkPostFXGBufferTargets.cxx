#include "vtkPostFXGBufferTargets.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkPostFXOpenGL.h"
#include "vtkPostFXQuad.h"
#include "vtkTextureObject.h"

//------------------------------------------------------------------------------
vtkPostFXGBufferTargets::vtkPostFXGBufferTargets() = default;

//------------------------------------------------------------------------------
vtkPostFXGBufferTargets::~vtkPostFXGBufferTargets() = default;

//------------------------------------------------------------------------------
vtkTextureObject* vtkPostFXGBufferTargets::NewDepthTexture(vtkOpenGLRenderWindow* renWin)
{
  vtkTextureObject* tex = vtkTextureObject::New();
  tex->SetContext(renWin);
  tex->SetWrapS(vtkTextureObject::ClampToEdge);
  tex->SetWrapT(vtkTextureObject::ClampToEdge);
  tex->SetMinificationFilter(vtkTextureObject::Nearest);
  tex->SetMagnificationFilter(vtkTextureObject::Nearest);
  return tex;
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferTargets::SetProjection(bool parallel, double depthA, double depthB)
{
  this->Parallel = parallel;
  this->DepthTerms[0] = static_cast<float>(depthA);
  this->DepthTerms[1] = static_cast<float>(depthB);
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferTargets::Allocate(vtkOpenGLRenderWindow* renWin, int width, int height,
  int depthFormat, bool normals, bool viewDepth, bool volumeOcclusion)
{
  if (this->DepthTexture && depthFormat != this->DepthFormat)
  {
    this->FrameBuffer->RemoveDepthAttachment();
    vtkPostFXQuad::ReleaseAndDelete(this->DepthTexture, renWin);
  }
  this->DepthFormat = depthFormat;
  if (!this->FrameBuffer)
  {
    this->FrameBuffer = vtkOpenGLFramebufferObject::New();
    this->FrameBuffer->SetContext(renWin);
  }
  if (!this->ColorTexture)
  {
    // RGBA16F, linearly filtered so effects may sample the color between texels.
    this->ColorTexture = vtkPostFXQuad::NewTarget(renWin, width, height, 4);
    ++this->NumberOfCreations;
  }
  // The geometry targets exist only while their input is captured.
  auto keep = [&](bool wanted, vtkTextureObject*& target, unsigned int attachment, auto create) {
    if (wanted && !target)
    {
      target = create();
      ++this->NumberOfCreations;
    }
    else if (!wanted && target)
    {
      this->FrameBuffer->RemoveColorAttachment(attachment); // detach before the texture goes
      vtkPostFXQuad::ReleaseAndDelete(target, renWin);
    }
  };
  // Unfiltered: a normal or an occlusion between two surfaces means nothing.
  auto unfiltered = [&](int components) {
    vtkTextureObject* target = vtkPostFXQuad::NewTarget(renWin, width, height, components);
    target->SetMinificationFilter(vtkTextureObject::Nearest);
    target->SetMagnificationFilter(vtkTextureObject::Nearest);
    return target;
  };
  // RGBA rather than RGB: RGB16F is not a required color-renderable format.
  keep(normals, this->NormalTexture, 1, [&] { return unfiltered(4); });
  // Linearly filtered: the stored code is affine in screen space on a plane
  // (see vtkPostFXGBufferPass.h). 32-bit: the whole point is its precision.
  keep(viewDepth, this->ViewDepthTexture, 2,
    [&] { return vtkPostFXQuad::NewFloat32ScalarTarget(renWin, width, height); });
  // Half floats: an occlusion in [0, 1] (or -1) needs no more.
  keep(volumeOcclusion, this->VolumeOcclusionTexture, 3, [&] { return unfiltered(1); });
  if (!this->DepthTexture)
  {
    this->DepthTexture = NewDepthTexture(renWin);
    // Linear: on a plane, window depth is affine in screen space, so a filtered
    // lookup between texel centres is the plane's depth; at texel centres
    // filtering returns the texel itself.
    this->DepthTexture->SetMinificationFilter(vtkTextureObject::Linear);
    this->DepthTexture->SetMagnificationFilter(vtkTextureObject::Linear);
    this->DepthTexture->AllocateDepth(width, height, this->DepthFormat);
    ++this->NumberOfCreations;
  }
  const bool resized = this->Size[0] != width || this->Size[1] != height;
  if (resized)
  {
    ++this->NumberOfResizes;
  }

  // Resize() is a no-op when the size did not change.
  for (vtkTextureObject* tex : { this->ColorTexture, this->NormalTexture, this->ViewDepthTexture,
         this->VolumeOcclusionTexture, this->DepthTexture })
  {
    if (tex)
    {
      tex->Resize(width, height);
    }
  }
  this->Size[0] = width;
  this->Size[1] = height;
  return resized;
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferTargets::Attach()
{
  // Attachment i holds target i of the table in vtkPostFXGBufferPass.h, or nothing.
  vtkTextureObject* targets[4] = { this->ColorTexture, this->NormalTexture, this->ViewDepthTexture,
    this->VolumeOcclusionTexture };
  for (unsigned int i = 0; i < 4; ++i)
  {
    if (targets[i])
    {
      this->FrameBuffer->AddColorAttachment(i, targets[i]);
    }
    else
    {
      this->FrameBuffer->RemoveColorAttachment(i);
    }
  }
  this->FrameBuffer->AddDepthAttachment(this->DepthTexture);
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferTargets::ReadDepthCodes(
  vtkTextureObject* depth, const char* name, vtkImageData* image) const
{
  if (!image || !depth || !depth->GetContext())
  {
    return false;
  }
  depth->GetContext()->MakeCurrent();
  image->SetDimensions(this->Size[0], this->Size[1], 1);
  vtkNew<vtkFloatArray> values;
  values->SetName(name);
  values->SetNumberOfTuples(static_cast<vtkIdType>(this->Size[0]) * this->Size[1]);
  depth->Activate();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_FLOAT, values->GetPointer(0));
  depth->Deactivate();
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    // Decode as shaders/vtkPostFXGBufferReadFS.glsl does.
    const float code = values->GetValue(i);
    const bool background = this->Parallel ? !(code < 1e29f) : !(code > 0.f);
    values->SetValue(i, background ? 0.f : (this->Parallel ? code : 1.f / code));
  }
  if (depth == this->ViewDepthTexture)
  {
    image->GetPointData()->SetScalars(values);
  }
  else
  {
    image->GetPointData()->AddArray(values);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferTargets::Activate(bool geometry, bool peeling)
{
  // Always four entries, GL_NONE for the closed ones: VTK 9.1's draw-buffer
  // cache compares only the first n entries, so shrinking from four buffers
  // to one is skipped and shaders that do not write the geometry targets
  // would leave garbage in them (seen with MIP volumes).
  // A geometry target that is not captured stays closed too.
  const unsigned int closed = GL_NONE;
  // The peel writes the (second) view depth alone.
  unsigned int buffers[4] = { peeling ? closed : GL_COLOR_ATTACHMENT0,
    geometry && this->NormalTexture && !peeling ? GL_COLOR_ATTACHMENT1 : closed,
    geometry && this->ViewDepthTexture ? GL_COLOR_ATTACHMENT2 : closed,
    geometry && this->VolumeOcclusionTexture && !peeling ? GL_COLOR_ATTACHMENT3 : closed };
  vtkOpenGLState* ostate = this->FrameBuffer->GetContext()->GetState();
  ostate->vtkDrawBuffers(4, buffers, this->FrameBuffer);

  this->BlendGeometryTargets(!geometry);
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferTargets::BlendGeometryTargets(bool blend)
{
  // Mesh geometry is written, not blended: VTK keeps blending on for opaque
  // geometry, and llvmpipe blends as dst + (src - dst) * alpha, which over
  // the parallel background code (1e30) cancels to 0 in float even at alpha
  // 1 (measured: every parallel-camera mesh lost its geometry). Blending is
  // per draw buffer since GL 3.0; the color keeps the global setting, and so
  // do the geometry targets for volumes (their shaders mask with alpha) and
  // every pass drawn after the capture.
  for (unsigned int target = 1; target <= 3; ++target)
  {
    if (!blend)
    {
      glDisablei(GL_BLEND, target);
    }
    else if (this->FrameBuffer->GetContext()->GetState()->GetEnumState(GL_BLEND))
    {
      glEnablei(GL_BLEND, target);
    }
  }
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferTargets::Clear(int width, int height)
{
  // Black, far depth, "no normal" (zero vector), a background view depth and
  // "no volume occlusion".
  vtkOpenGLState* ostate = this->FrameBuffer->GetContext()->GetState();
  vtkOpenGLState::ScopedglViewport vsaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglClearColor clearSaver(ostate);
  vtkOpenGLState::ScopedglDepthMask maskSaver(ostate);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglViewport(0, 0, width, height);
  ostate->vtkglDepthMask(GL_TRUE);
  this->Activate(true);
  ostate->vtkglClearColor(0.f, 0.f, 0.f, 0.f);
  ostate->vtkglClearDepth(1.0);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (this->ViewDepthTexture)
  {
    const float background[4] = { this->GetBackgroundDepthCode(), 0.f, 0.f, 0.f };
    glClearBufferfv(GL_COLOR, 2, background);
  }
  if (this->VolumeOcclusionTexture)
  {
    const float none[4] = { -1.f, 0.f, 0.f, 0.f };
    glClearBufferfv(GL_COLOR, 3, none);
  }
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferTargets::IsBoundForDrawing() const
{
  if (!this->FrameBuffer || !this->FrameBuffer->GetContext())
  {
    return false;
  }
  unsigned int binding = 0, buffer = 0;
  this->FrameBuffer->GetContext()->GetState()->GetCurrentDrawFramebufferState(binding, buffer);
  return binding == this->FrameBuffer->GetFBOIndex();
}

//------------------------------------------------------------------------------
bool vtkPostFXGBufferTargets::HoldsGraphicsResources() const
{
  return this->FrameBuffer || this->ColorTexture || this->NormalTexture || this->ViewDepthTexture ||
    this->VolumeOcclusionTexture || this->DepthTexture;
}

//------------------------------------------------------------------------------
void vtkPostFXGBufferTargets::ReleaseGraphicsResources(vtkWindow* w)
{
  vtkPostFXQuad::ReleaseAndDelete(this->FrameBuffer, w);
  for (vtkTextureObject** tex : { &this->ColorTexture, &this->NormalTexture,
         &this->ViewDepthTexture, &this->VolumeOcclusionTexture, &this->DepthTexture })
  {
    vtkPostFXQuad::ReleaseAndDelete(*tex, w);
  }
}
