#include "PostFXTestUtilities.h"

#include "PostFXMeshReader.h"
#include "PostFXVolumeReader.h"

#include "PostFXDemoScene.h"

#include "vtkActor.h"
#include "vtkColorTransferFunction.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOutputWindow.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXImageError.h"
#include "vtkPostFXReferenceAO.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

namespace PostFXTest
{
vtkSmartPointer<vtkRenderWindow> MakeWindow(vtkRenderer* renderer, int width, int height)
{
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  if (renderer)
  {
    window->AddRenderer(renderer);
  }
  return window;
}

int CountGLErrors(vtkRenderWindow* window, const std::string& where)
{
  window->MakeCurrent();
  int count = 0;
  for (GLenum error = glGetError(); error != GL_NO_ERROR && count < 32; error = glGetError())
  {
    std::cerr << "GL error 0x" << std::hex << error << std::dec << " " << where << "\n";
    ++count;
  }
  return count;
}

vtkSmartPointer<vtkActor> MakePlane(
  const double origin[3], const double point1[3], const double point2[3])
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(origin[0], origin[1], origin[2]);
  plane->SetPoint1(point1[0], point1[1], point1[2]);
  plane->SetPoint2(point2[0], point2[1], point2[2]);
  plane->SetResolution(4, 4);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.8, 0.8, 0.8);
  return actor;
}

void AddCreaseScene(vtkRenderer* renderer, double cameraX)
{
  const double floorOrigin[3] = { -5, 0, -5 }, floorP1[3] = { 5, 0, -5 }, floorP2[3] = { -5, 0, 5 };
  const double wallOrigin[3] = { -5, 0, -2 }, wallP1[3] = { 5, 0, -2 }, wallP2[3] = { -5, 6, -2 };
  renderer->AddActor(MakePlane(floorOrigin, floorP1, floorP2));
  renderer->AddActor(MakePlane(wallOrigin, wallP1, wallP2));
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(cameraX, 4, 8);
  camera->SetFocalPoint(0, 0, -2);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange();
}

Statistics Measure(vtkImageData* image, int x0, int y0, int x1, int y1)
{
  Statistics stats;
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* values = image->GetPointData()->GetScalars();
  double sum = 0.0;
  stats.Min = 1e300;
  stats.Max = -1e300;
  for (int y = std::max(0, y0); y <= std::min(dims[1] - 1, y1); ++y)
  {
    for (int x = std::max(0, x0); x <= std::min(dims[0] - 1, x1); ++x)
    {
      const double v = values->GetComponent(static_cast<vtkIdType>(y) * dims[0] + x, 0);
      if (!std::isfinite(v))
      {
        ++stats.NonFinite;
        continue;
      }
      sum += v;
      stats.Min = std::min(stats.Min, v);
      stats.Max = std::max(stats.Max, v);
      ++stats.Count;
    }
  }
  stats.Mean = stats.Count ? sum / stats.Count : 0.0;
  return stats;
}

bool CheckOcclusionValues(vtkImageData* occlusion, vtkImageData* covered)
{
  int dims[3];
  occlusion->GetDimensions(dims);
  const Statistics all = Measure(occlusion, 0, 0, dims[0] - 1, dims[1] - 1);
  const bool inRange =
    Check(all.NonFinite == 0 && all.Min >= 0.0 && all.Max <= 1.0, "finite occlusion in [0, 1]");
  vtkDataArray* mask = covered->GetPointData()->GetScalars();
  vtkDataArray* values = occlusion->GetPointData()->GetScalars();
  const vtkIdType pixels = std::min(occlusion->GetNumberOfPoints(), covered->GetNumberOfPoints());
  double background = 0.0;
  for (vtkIdType i = 0; i < pixels; ++i)
  {
    if (mask->GetComponent(i, 0) == 0)
    {
      background = std::max(background, values->GetComponent(i, 0));
    }
  }
  return Check(background == 0.0, "no occlusion on the background") && inRange;
}

vtkSmartPointer<vtkImageData> ReadWindow(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkFloatArray> pixels;
  window->GetRGBAPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  vtkNew<vtkImageData> image;
  image->SetDimensions(size[0], size[1], 1);
  image->GetPointData()->SetScalars(pixels);
  return image;
}

vtkSmartPointer<vtkImageData> RenderWith(
  vtkRenderer* renderer, vtkRenderWindow* window, vtkRenderPass* pass)
{
  renderer->SetPass(pass);
  window->Render();
  return ReadWindow(window);
}

vtkStandardNewMacro(PatternPass);

void PatternPass::Render(const vtkRenderState* s)
{
  vtkOpenGLRenderWindow* renWin =
    static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();
  int width = 0, height = 0;
  if (auto* fbo = vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer()))
  {
    fbo->GetLastSize(width, height);
  }
  else
  {
    s->GetRenderer()->GetTiledSize(&width, &height);
  }
  vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglScissor boxSaver(ostate);
  vtkOpenGLState::ScopedglClearColor colorSaver(ostate);
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  ostate->vtkglScissor(0, 0, width, height);
  ostate->vtkglClearColor(Background[0], Background[1], Background[2], 1.f);
  ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  if (RectWidth > 0 && RectHeight > 0)
  {
    ostate->vtkglScissor(RectX, RectY, RectWidth, RectHeight);
    ostate->vtkglClearColor(RectValue, RectValue, RectValue, 1.f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  }
  if (PixelX >= 0 && PixelY >= 0)
  {
    ostate->vtkglScissor(PixelX, PixelY, 1, 1);
    ostate->vtkglClearColor(PixelValue, PixelValue, PixelValue, 1.f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
  }
  this->NumberOfRenderedProps = 1;
}

namespace
{
// Read the file at `relativePath` under the data root given with -D with
// `read`, printing the reader's problem when it fails.
template <typename Read>
auto ReadData(int argc, char* argv[], const std::string& relativePath, Read read)
{
  vtkNew<vtkTesting> testing;
  testing->AddArguments(argc, argv);
  std::string problem;
  auto data = read(std::string(testing->GetDataRoot()) + "/" + relativePath, problem);
  if (!data)
  {
    std::cerr << problem << "\n";
  }
  return data;
}
}

vtkSmartPointer<vtkPolyData> ReadDataMesh(int argc, char* argv[], const std::string& relativePath)
{
  return ReadData(argc, argv, relativePath, PostFXDemo::ReadMesh);
}

vtkSmartPointer<vtkImageData> ReadDataVolume(
  int argc, char* argv[], const std::string& relativePath)
{
  return ReadData(argc, argv, relativePath, PostFXDemo::ReadVolume);
}

vtkSmartPointer<vtkVolume> MakeBoxVolume(
  const double bounds[6], double spacing, double opacityInside, double sampleDistance)
{
  vtkNew<vtkImageData> field;
  const double margin = 2.5 * spacing;
  field->SetOrigin(bounds[0] - margin, bounds[2] - margin, bounds[4] - margin);
  field->SetSpacing(spacing, spacing, spacing);
  int dims[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    const double extent = bounds[2 * axis + 1] - bounds[2 * axis] + 2 * margin;
    dims[axis] = static_cast<int>(std::lround(extent / spacing)) + 1;
  }
  field->SetDimensions(dims);
  field->AllocateScalars(VTK_FLOAT, 1);
  float* values = static_cast<float*>(field->GetScalarPointer());
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const double p[3] = { field->GetOrigin()[0] + i * spacing,
          field->GetOrigin()[1] + j * spacing, field->GetOrigin()[2] + k * spacing };
        bool inside = true;
        for (int axis = 0; axis < 3; ++axis)
        {
          inside = inside && p[axis] > bounds[2 * axis] && p[axis] < bounds[2 * axis + 1];
        }
        *values++ = inside ? 1.f : 0.f;
      }
    }
  }
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(field);
  mapper->AutoAdjustSampleDistancesOff();
  mapper->SetSampleDistance(sampleDistance);
  vtkNew<vtkPiecewiseFunction> opacity; // a step at 0.5
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.499, 0.0);
  opacity->AddPoint(0.501, opacityInside);
  opacity->AddPoint(1.0, opacityInside);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.8, 0.8, 0.8);
  color->AddRGBPoint(1.0, 0.8, 0.8, 0.8);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->GetProperty()->SetScalarOpacity(opacity);
  volume->GetProperty()->SetColor(color);
  volume->GetProperty()->SetInterpolationTypeToLinear();
  volume->GetProperty()->ShadeOn();
  return volume.Get();
}

DefaultSceneWithAO::DefaultSceneWithAO()
{
  this->AO->SetRadius(PostFXDemo::BuildDefaultScene(this->Renderer));
  this->AO->SetDelegatePass(this->Steps);
}

bool Check(bool condition, const std::string& message)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << message << "\n";
  }
  return condition;
}

double MeanBrightness(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  double sum = 0.0;
  const vtkIdType values = pixels->GetNumberOfValues();
  for (vtkIdType i = 0; i < values; ++i)
  {
    sum += pixels->GetValue(i);
  }
  return values ? sum / (255.0 * values) : 0.0;
}

double MaxAbsDifference(vtkImageData* image, vtkImageData* reference)
{
  int a[3], b[3];
  image->GetDimensions(a);
  reference->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2] || !image->GetPointData()->GetScalars())
  {
    return std::numeric_limits<double>::infinity();
  }
  vtkNew<vtkPostFXImageError> error;
  error->SetInputData(image);
  error->SetReferenceData(reference);
  error->Update();
  return error->GetMaxError();
}

vtkSmartPointer<vtkImageData> Occlusion(vtkPostFXSSAOPass* ao)
{
  vtkNew<vtkImageData> occlusion;
  ao->ReadOcclusion(occlusion);
  return occlusion.Get();
}

namespace
{
class CountingOutputWindow : public vtkOutputWindow
{
public:
  static CountingOutputWindow* New();
  vtkTypeMacro(CountingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (this->GetCurrentMessageType() == vtkOutputWindow::MESSAGE_TYPE_ERROR)
    {
      ++this->Errors;
    }
    else if (this->GetCurrentMessageType() == vtkOutputWindow::MESSAGE_TYPE_WARNING ||
      this->GetCurrentMessageType() == vtkOutputWindow::MESSAGE_TYPE_GENERIC_WARNING)
    {
      ++this->Warnings;
    }
    this->Text += text;
    std::cerr << text;
  }
  int Errors = 0;
  int Warnings = 0;
  std::string Text;
};
vtkStandardNewMacro(CountingOutputWindow);
}

MessageCounter::MessageCounter()
  : Previous(vtkOutputWindow::GetInstance())
  , Counting(vtkSmartPointer<CountingOutputWindow>::New())
{
  vtkOutputWindow::SetInstance(this->Counting);
}

MessageCounter::~MessageCounter()
{
  vtkOutputWindow::SetInstance(this->Previous);
}

int MessageCounter::GetErrors() const
{
  return static_cast<CountingOutputWindow*>(this->Counting.Get())->Errors;
}

int MessageCounter::GetWarnings() const
{
  return static_cast<CountingOutputWindow*>(this->Counting.Get())->Warnings;
}

std::string MessageCounter::GetText() const
{
  return static_cast<CountingOutputWindow*>(this->Counting.Get())->Text;
}

std::vector<int> AOMethods()
{
  std::vector<int> all;
  for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
  {
    all.push_back(method);
  }
  return all;
}

std::vector<AOConfiguration> AOConfigurations()
{
  std::vector<AOConfiguration> all;
  for (int method : AOMethods())
  {
    all.push_back({ method, false });
  }
  all.push_back({ vtkPostFXSSAOPass::Hemisphere, true });
  all.push_back({ vtkPostFXSSAOPass::Horizon, true });
  return all;
}

ReferenceImages ComputeReferenceAO(
  vtkRenderer* renderer, int width, int height, double radius, int raysPerPixel)
{
  vtkNew<vtkPostFXReferenceAO> reference;
  reference->SetRenderer(renderer);
  reference->SetImageSize(width, height);
  reference->SetRadius(radius);
  reference->SetRaysPerPixel(raysPerPixel);
  reference->Update();
  ReferenceImages images;
  for (auto* image : { &images.Occlusion, &images.Covered })
  {
    *image = vtkSmartPointer<vtkImageData>::New();
    (*image)->SetDimensions(width, height, 1);
  }
  images.Occlusion->GetPointData()->SetScalars(
    reference->GetOutput()->GetPointData()->GetArray("Occlusion"));
  images.Covered->GetPointData()->SetScalars(
    reference->GetOutput()->GetPointData()->GetArray("Covered"));
  return images;
}

vtkSmartPointer<vtkImageData> RenderOcclusion(
  vtkRenderWindow* window, vtkPostFXSSAOPass* ao, const AOConfiguration& c)
{
  ao->SetMethod(c.Method);
  ao->SetHalfResolution(c.HalfResolution);
  window->Render();
  vtkNew<vtkImageData> occlusion;
  if (!Check(ao->ReadOcclusion(occlusion), "occlusion read back"))
  {
    return nullptr;
  }
  return occlusion.GetPointer();
}

bool ForEachConfiguration(vtkRenderWindow* window, vtkPostFXSSAOPass* ao,
  const std::vector<AOConfiguration>& configurations,
  const std::function<bool(const AOConfiguration&, vtkImageData*)>& check)
{
  bool ok = true;
  for (const AOConfiguration& c : configurations)
  {
    vtkSmartPointer<vtkImageData> occlusion = RenderOcclusion(window, ao, c);
    ok &= occlusion && check(c, occlusion);
  }
  return ok;
}

AOView::AOView(vtkRenderer* renderer, int width, int height, double radius)
{
  this->Window = MakeWindow(renderer, width, height);
  this->AO->SetDelegatePass(this->Steps);
  this->AO->SetRadius(radius);
  renderer->SetPass(this->AO);
}

double MaskedRMSE(vtkImageData* image, vtkImageData* reference, vtkImageData* mask)
{
  vtkNew<vtkPostFXImageError> error;
  error->SetInputData(image);
  error->SetReferenceData(reference);
  error->SetMaskData(mask);
  error->Update();
  return error->GetRMSE();
}

DefaultSceneReference::DefaultSceneReference(int width, int height, int raysPerPixel)
{
  this->Radius = PostFXDemo::BuildDefaultScene(this->Renderer);
  this->Window = MakeWindow(this->Renderer, width, height);
  this->AO->SetDelegatePass(this->Steps);
  this->AO->SetRadius(this->Radius);
  this->Renderer->SetPass(this->AO);
  this->Window->Render(); // the camera as rendered, for the reference
  this->Reference = ComputeReferenceAO(this->Renderer, width, height, this->Radius, raysPerPixel);
}

void PixelRay(
  vtkRenderer* renderer, int width, int height, int i, int j, double origin[3], double direction[3])
{
  vtkNew<vtkMatrix4x4> clipToWorld;
  clipToWorld->DeepCopy(renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    static_cast<double>(width) / height, -1, 1));
  clipToWorld->Invert();
  const double x = 2.0 * (i + 0.5) / width - 1.0, y = 2.0 * (j + 0.5) / height - 1.0;
  double ends[2][3];
  for (int end = 0; end < 2; ++end)
  {
    const double ndc[4] = { x, y, end == 0 ? -1.0 : 1.0, 1.0 };
    double world[4];
    clipToWorld->MultiplyPoint(ndc, world);
    for (int k = 0; k < 3; ++k)
    {
      ends[end][k] = world[k] / world[3];
    }
  }
  double length = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    origin[k] = ends[0][k];
    direction[k] = ends[1][k] - ends[0][k];
    length += direction[k] * direction[k];
  }
  length = std::sqrt(length);
  for (int k = 0; k < 3; ++k)
  {
    direction[k] /= length;
  }
}
}
