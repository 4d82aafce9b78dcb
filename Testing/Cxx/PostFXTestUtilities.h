// Helpers shared by the PostFX rendering tests.
#ifndef PostFXTestUtilities_h
#define PostFXTestUtilities_h

#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkActor;
class vtkImageData;
class vtkOutputWindow;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;

namespace PostFXTest
{
/** An offscreen, single-sampled window of the given size holding `renderer`. */
vtkSmartPointer<vtkRenderWindow> MakeWindow(vtkRenderer* renderer, int width, int height);

/** Drain glGetError; returns the number of errors seen and prints them. */
int CountGLErrors(vtkRenderWindow* window, const std::string& where);

/** A flat quad with corners origin, point1, point2 (a vtkPlaneSource), gray, lit. */
vtkSmartPointer<vtkActor> MakePlane(
  const double origin[3], const double point1[3], const double point2[3]);

/**
 * The crease scene of the AO tests: a 10 x 10 floor (y = 0, z in [-5, 5]) meeting
 * a 6 high wall at z = -2, seen from (cameraX, 4, 8) looking at the crease's
 * middle (0, 0, -2), y up. The crease line projects to one image row.
 */
void AddCreaseScene(vtkRenderer* renderer, double cameraX = 0.0);

/** Statistics of the first scalar component over the pixels in [x0,x1]x[y0,y1]. */
struct Statistics
{
  double Mean = 0.0;
  double Min = 0.0;
  double Max = 0.0;
  long Count = 0;
  long NonFinite = 0;
};
Statistics Measure(vtkImageData* image, int x0, int y0, int x1, int y1);

/** Occlusion finite and in [0, 1], and 0 on the background (where `covered` is 0). */
bool CheckOcclusionValues(vtkImageData* occlusion, vtkImageData* covered);

/** The window's RGBA pixels as floats in [0, 1] (what the user sees). */
vtkSmartPointer<vtkImageData> ReadWindow(vtkRenderWindow* window);

/** Set `pass` on the renderer, render one frame and read the window back. */
vtkSmartPointer<vtkImageData> RenderWith(
  vtkRenderer* renderer, vtkRenderWindow* window, vtkRenderPass* pass);

/**
 * A delegate pass for bloom tests: clears its target to `Background`, fills an
 * optional rectangle with `RectValue` and sets one pixel (`PixelX`, `PixelY`;
 * < 0 for none) to `PixelValue`
 * (values above 1 survive in PostFX's float color target).
 */
class PatternPass : public vtkRenderPass
{
public:
  static PatternPass* New();
  vtkTypeMacro(PatternPass, vtkRenderPass);
  void Render(const vtkRenderState* s) override;

  float Background[3] = { 0.f, 0.f, 0.f };
  int PixelX = -1;
  int PixelY = -1;
  float PixelValue = 1.f;
  // An optional gray rectangle (RectWidth = 0: none).
  int RectX = 0, RectY = 0, RectWidth = 0, RectHeight = 0;
  float RectValue = 1.f;

protected:
  PatternPass() = default;
};

/**
 * Read a mesh from the data root given with -D (Testing/Data) with
 * PostFXDemo::ReadMesh, e.g. "meshes/bunny.ply"; prints the problem and
 * returns nullptr when unreadable.
 */
vtkSmartPointer<vtkPolyData> ReadDataMesh(int argc, char* argv[], const std::string& relativePath);

/**
 * Read a volume from the data root (-D) with PostFXDemo::ReadVolume, e.g.
 * "volumes/headsq/quarter.1"; prints the problem and returns nullptr on failure.
 */
vtkSmartPointer<vtkImageData> ReadDataVolume(
  int argc, char* argv[], const std::string& relativePath);

/**
 * The default procedural scene with the first link of the usual chain:
 * render steps -> Crytek SSAO at the scene's AO radius (not yet set on the
 * renderer: tests choose the top of the chain).
 */
struct DefaultSceneWithAO
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkPostFXSSAOPass> AO;
  DefaultSceneWithAO();
};

/**
 * A volume that is a solid box: point scalars 1 inside `bounds`, 0 outside, on
 * a grid of `spacing` offset by half a spacing so the trilinear 0.5 level lies
 * on the box faces; opacity `opacityInside` above 0.5 (a step), none below;
 * GPU ray casting at a fixed `sampleDistance`, shaded, light gray.
 */
vtkSmartPointer<vtkVolume> MakeBoxVolume(
  const double bounds[6], double spacing, double opacityInside, double sampleDistance);

/** Fail-fast check: prints the message and returns false when !condition. */
bool Check(bool condition, const std::string& message);

/**
 * Mean of the window's RGB values in [0, 1], read back as 8-bit (cheap even at
 * 4096x4096, where a float read-back would take 256 MB).
 */
double MeanBrightness(vtkRenderWindow* window);

/** Largest absolute difference of the first components (+inf if the sizes differ). */
double MaxAbsDifference(vtkImageData* image, vtkImageData* reference);

/** The occlusion of `ao`'s last frame (an empty image before the first). */
vtkSmartPointer<vtkImageData> Occlusion(vtkPostFXSSAOPass* ao);

/**
 * Counts the errors and warnings VTK prints while it lives (it replaces the
 * global vtkOutputWindow and restores the previous one), still printing them.
 */
class MessageCounter
{
public:
  MessageCounter();
  ~MessageCounter();
  int GetErrors() const;
  int GetWarnings() const;
  /** Text of every message counted so far. */
  std::string GetText() const;

private:
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkSmartPointer<vtkOutputWindow> Counting;
};

/** Every AO method, in enum order (vtkPostFXSSAOPass's method table). */
std::vector<int> AOMethods();

/** What the AO tests sweep: every method, and Hemisphere and Horizon at half resolution. */
struct AOConfiguration
{
  int Method;
  bool HalfResolution;
};
std::vector<AOConfiguration> AOConfigurations();

/**
 * Switch `ao` to configuration `c`, render one frame and read the occlusion
 * back; nullptr (and a failed check printed) when it cannot be read.
 */
vtkSmartPointer<vtkImageData> RenderOcclusion(
  vtkRenderWindow* window, vtkPostFXSSAOPass* ao, const AOConfiguration& c);

/**
 * RenderOcclusion for each of `configurations`, handing each image to
 * `check`; true when every image was read and every check passed.
 */
bool ForEachConfiguration(vtkRenderWindow* window, vtkPostFXSSAOPass* ao,
  const std::vector<AOConfiguration>& configurations,
  const std::function<bool(const AOConfiguration&, vtkImageData*)>& check);

/**
 * A width x height window showing `renderer` through render steps ->
 * vtkPostFXSSAOPass (its defaults) at AO radius `radius`, set on the renderer.
 */
struct AOView
{
  AOView(vtkRenderer* renderer, int width, int height, double radius);
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkPostFXSSAOPass> AO;
};

/** RMSE of `image` against `reference` over the pixels where `mask` is 1. */
double MaskedRMSE(vtkImageData* image, vtkImageData* reference, vtkImageData* mask);

/**
 * The ray-traced reference AO (vtkPostFXReferenceAO) of the renderer's scene,
 * as two one-component images: the occlusion and the pixels it covers.
 */
struct ReferenceImages
{
  vtkSmartPointer<vtkImageData> Occlusion;
  vtkSmartPointer<vtkImageData> Covered;
};
ReferenceImages ComputeReferenceAO(
  vtkRenderer* renderer, int width, int height, double radius, int raysPerPixel);

/**
 * The set-up of the tests that compare AO with the reference on the default
 * scene: the scene in a width x height window under render steps -> a
 * vtkPostFXSSAOPass (its defaults, the scene's radius), rendered once, and the
 * reference AO (`raysPerPixel` rays) for the camera as rendered.
 */
struct DefaultSceneReference
{
  DefaultSceneReference(int width, int height, int raysPerPixel);
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkPostFXSSAOPass> AO;
  double Radius = 0.0;
  ReferenceImages Reference;
};

/**
 * The world-space ray through the centre of pixel (i, j) (row 0 at the bottom)
 * of a width x height view of the renderer's active camera, built from the
 * camera's composite projection as the GPU uses it: `origin` on the near
 * plane, `direction` a unit vector. Geometry tests use it to classify pixels
 * analytically (which surface a pixel sees, and where).
 */
void PixelRay(vtkRenderer* renderer, int width, int height, int i, int j, double origin[3],
  double direction[3]);
}

#endif
