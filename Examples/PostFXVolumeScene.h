/**
 * Volumes for the PostFX examples and tests: transfer-function presets and a
 * scene that frames a volume (with optional meshes inside it) for the GPU ray
 * caster. Reading them: PostFXVolumeReader.h.
 */
#ifndef PostFXVolumeScene_h
#define PostFXVolumeScene_h

#include "vtkSmartPointer.h"

#include <string>

class vtkImageData;
class vtkPolyData;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;

namespace PostFXDemo
{
/** The transfer-function presets ApplyTransferFunction knows, for help texts. */
const char* TransferFunctionPresets();

/**
 * Set color and scalar opacity of `property` for the scalar range `range`.
 * Presets place their ramps at fractions of the range, so one preset suits
 * CT, MR and simulation data alike:
 * - ramp (default): opacity rising linearly over the upper 90% of the range
 * - skin: a soft tissue layer from 10% of the range, skin colored
 * - soft: the same tissue as a faint haze, denser material transparent (for
 *   meshes inside it, e.g. an isosurface of the bone)
 * - bone: only the top 70% (dense material), ivory, nearly opaque
 * - glow: "bone" with dim surfaces and a bright dense band, its color scaled
 *   by about 3 (the mapper's FinalColorWindow) so the band exceeds 1 and blooms
 * - points:V:O,V:O,...: opacity O at scalar V (data units), gray
 * Returns false with `problem` for an unknown preset or bad point list.
 */
bool ApplyTransferFunction(vtkVolumeProperty* property, const std::string& preset,
  const double range[2], std::string& problem);

/**
 * A volume of `image` with vtkSmartVolumeMapper (GPU ray casting), linear
 * interpolation, shading, the given preset and blend mode
 * (vtkVolumeMapper::COMPOSITE_BLEND, MAXIMUM_INTENSITY_BLEND, ...).
 */
vtkSmartPointer<vtkVolume> MakeVolume(
  vtkImageData* image, const std::string& preset, int blendMode, std::string& problem);

/**
 * Add `volume` (and `mesh`, when given, e.g. an isosurface inside it) with a
 * camera looking at the volume's front (-y side) with `up` (0 = x, 1 = y,
 * 2 = z) pointing `upSign` (+1 or -1). Returns a suitable AO radius (a few
 * percent of the volume's size: 8%).
 */
double BuildVolumeScene(
  vtkRenderer* renderer, vtkVolume* volume, vtkPolyData* mesh, int up = 2, int upSign = 1);

/** The isosurface of `image` at `value` (flying edges, with normals). */
vtkSmartPointer<vtkPolyData> Isosurface(vtkImageData* image, double value);
}

#endif
