#include "vtkPostFXFrame.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkProp.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"

//------------------------------------------------------------------------------
vtkPostFXFrame vtkPostFXFrame::Begin(const vtkRenderState* s)
{
  vtkPostFXFrame frame;
  frame.State = s;
  frame.Renderer = s->GetRenderer();
  frame.Window = vtkOpenGLRenderWindow::SafeDownCast(frame.Renderer->GetRenderWindow());
  vtkPostFXGBufferPass::GetTargetRegion(s, frame.Region);
  vtkCamera* camera = frame.Renderer->GetActiveCamera();
  frame.Projection = vtkPostFXMath::ProjectionFromMatrix(
    camera->GetProjectionTransformMatrix(frame.Renderer->GetTiledAspectRatio(), -1, 1));
  vtkMatrix4x4::DeepCopy(frame.WorldToView, camera->GetViewTransformMatrix());
  for (int i = 0; i < s->GetPropArrayCount() && !frame.AnySurfaceForAO; ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    frame.AnySurfaceForAO = prop->GetVisibility() && HasSurfaceForAO(prop);
  }
  return frame;
}

//------------------------------------------------------------------------------
bool vtkPostFXFrame::HasSurfaceForAO(vtkProp* prop)
{
  // vtkVolume reports opaque geometry whatever its blend mode: ask its mapper.
  if (vtkVolume* volume = vtkVolume::SafeDownCast(prop))
  {
    vtkVolumeMapper* mapper = vtkVolumeMapper::SafeDownCast(volume->GetMapper());
    return mapper &&
      (mapper->GetBlendMode() == vtkVolumeMapper::COMPOSITE_BLEND ||
        mapper->GetBlendMode() == vtkVolumeMapper::ISOSURFACE_BLEND);
  }
  return prop->HasOpaqueGeometry() != 0;
}
