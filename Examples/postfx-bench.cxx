// postfx-bench: time against error for every AO method, against a ray-traced
// reference, with VTK's own vtkSSAOPass as the yardstick, all in one process.
//
//   postfx-bench [--quick] [--images] [--effects-only | --progressive-only |
//                --methods 'Method Preset,...'] --output DIR [--data DIR]
//   postfx-bench --list-methods
//
// Writes DIR/results.csv and PNG charts: pareto-<scene>.png (AO time against
// RMSE, Pareto front dashed), scaling-pixels.png and scaling-triangles.png;
// and DIR/effects.csv: bloom methods (time and spread), the cost of enabled
// effects with nothing to do, unchanged frames, and the price of capturing.
// --progressive-only writes DIR/progressive.csv and progressive-<scene>.png,
// progressive-noise-<scene>.png instead: the progressive mode's error against
// the reference, and its noise, against the number of frames averaged.
// --list-methods prints the PostFX AO methods' names (the rows they get), one a line.
//
// AO time is the glFinish-fenced time of a frame with the AO pass minus that of
// the same frame without it: the median of the paired differences (each AO
// frame against the plain frame just before it) and the difference of the
// minima, over repetitions interleaved with the plain frames. The GL_TIME_ELAPSED times are written too (gpu_ms_*),
// but on Mesa's llvmpipe they miss rendering that is still binned when the
// query ends (a plain frame reads 0.01 ms there), so the fenced time leads. Errors are measured on occlusion (not composited color) over pixels the
// reference covers and the plain render lights.
#include "PostFXDataRoot.h"
#include "PostFXDemoScene.h"
#include "PostFXImageWriter.h"
#include "PostFXMeshReader.h"
#include "bench/PostFXCharts.h"
#include "bench/PostFXFloorPass.h"
#include "bench/PostFXTimedPass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXBloomPass.h"
#include "vtkRenderState.h"
#include "vtk_glew.h"
#include "vtkPostFXImageError.h"
#include "vtkPostFXReferenceAO.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSSAOPass.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();

struct Settings
{
  bool Quick = false;
  std::string Output;
  std::string Data = PostFXDemo::DefaultDataRoot();
  // Timing
  std::vector<int> Resolutions = { 512, 1024, 2048 };
  int WarmUp = 3;
  int Repetitions = 9;
  // Error
  int ErrorWidth = 512;
  int ErrorHeight = 384;
  int ReferenceRays = 256;
  std::vector<long> TriangleCounts = { 10000, 100000, 1000000, 10000000 };
  bool Images = false;      // also write the AO images compared (PNG, white = open)
  bool EffectsOnly = false; // only the effects and skipping measurements
  bool PresetSearch = false; // a grid of Horizon/Hemisphere sample counts at the error size
  // Progressive mode: error against frames averaged (--progressive-only)
  bool ProgressiveOnly = false;
  // --methods: only these configurations ("Method Preset", comma-separated),
  // no triangle sweep and no effects: a quick look at a few methods.
  std::vector<std::string> OnlyMethods;
  int ProgressiveFrames = 32;
  int ProgressiveReferenceRays = 1024; // its own noise floor must sit below the curves
};

// One AO configuration of the sweep.
struct Method
{
  std::string Name;   // Crytek, DepthOnly, vtkSSAOPass, GBufferReadFloor
  std::string Preset; // PostFX quality preset ("seed": the seed's parameters) or kNN
  std::string Params;
  // Builds the chain over `steps` for AO radius `radius`.
  std::function<vtkSmartPointer<vtkRenderPass>(vtkRenderPass* steps, double radius)> Make;
  bool HasOcclusion = true; // false for the floor pass
};

std::vector<Method> Methods();

// What the first sample count of a method with presets counts (the params column).
std::string CountName(int method)
{
  return method == vtkPostFXSSAOPass::Horizon ? "slices" : "directions";
}

// The preset search's grid: Horizon slices x steps and Hemisphere directions x
// steps (custom sample counts), with vtkSSAOPass k32 and the floor as yardsticks.
std::vector<Method> SearchMethods()
{
  std::vector<Method> methods;
  for (int method : { vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::Hemisphere })
  {
    const bool horizon = method == vtkPostFXSSAOPass::Horizon;
    const std::vector<int> directions = horizon ? std::vector<int>{ 1, 2, 3, 4, 6 }
                                                : std::vector<int>{ 4, 8, 12, 16, 24, 32 };
    const std::vector<int> steps = horizon ? std::vector<int>{ 2, 4, 6, 8, 12, 16 }
                                           : std::vector<int>{ 2, 3, 4, 6, 8 };
    for (int d : directions)
    {
      for (int st : steps)
      {
        Method m;
        m.Name = vtkPostFXSSAOPass::GetMethodName(method);
        m.Preset = std::to_string(d) + "x" + std::to_string(st);
        m.Params = CountName(method) + "=" + std::to_string(d) +
          ";steps=" + std::to_string(st) + ";blur=1";
        m.Make = [method, d, st](vtkRenderPass* scene, double radius) {
          vtkNew<vtkPostFXSSAOPass> ao;
          ao->SetMethod(method);
          ao->SetCustomSampleCounts(d, st);
          ao->SetRadius(radius);
          ao->ReuseUnchangedOcclusionOff(); // every timed frame computes
          ao->SetDelegatePass(scene);
          return vtkSmartPointer<vtkRenderPass>(ao.Get());
        };
        methods.push_back(m);
      }
    }
  }
  for (const Method& m : Methods())
  {
    if (m.Preset == "k32" || m.Name == "GBufferReadFloor")
    {
      methods.push_back(m);
    }
  }
  return methods;
}

std::vector<Method> Methods()
{
  std::vector<Method> methods;
  // Every method of the table: those without presets (the seed's) with their
  // own parameters, blur on and off; the others at every preset.
  for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
  {
    const bool presets = vtkPostFXSSAOPass::GetMethodUsesQuality(method);
    const std::vector<std::pair<int, bool>> configurations = presets // (quality, blur)
      ? std::vector<std::pair<int, bool>>{ { vtkPostFXSSAOPass::Low, true },
          { vtkPostFXSSAOPass::Medium, true }, { vtkPostFXSSAOPass::High, true },
          { vtkPostFXSSAOPass::Ultra, true } }
      : std::vector<std::pair<int, bool>>{ { vtkPostFXSSAOPass::High, true },
          { vtkPostFXSSAOPass::High, false } };
    for (const auto& configuration : configurations)
    {
      const int quality = configuration.first;
      const bool blur = configuration.second;
      static const char* const names[] = { "Low", "Medium", "High", "Ultra" };
      vtkNew<vtkPostFXSSAOPass> probe;
      probe->SetMethod(method);
      probe->SetQuality(quality);
      int directions = 0, steps = 0;
      probe->GetSampleCounts(directions, steps);
      Method m;
      m.Name = vtkPostFXSSAOPass::GetMethodName(method);
      m.Preset = presets ? names[quality] : "seed";
      m.Params = presets ? CountName(method) + "=" + std::to_string(directions) +
          ";steps=" + std::to_string(steps)
                         : "samples=" + std::to_string(directions * steps);
      m.Params += std::string(";blur=") + (blur ? "1" : "0");
      m.Make = [method, quality, blur](vtkRenderPass* steps, double radius) {
        vtkNew<vtkPostFXSSAOPass> ao;
        ao->SetMethod(method);
        ao->SetQuality(quality);
        ao->SetBlur(blur);
        ao->SetRadius(radius);
        // Every timed frame is the same frame: without this the pass would
        // (rightly) reuse its occlusion and the benchmark would time nothing.
        ao->ReuseUnchangedOcclusionOff();
        ao->SetDelegatePass(steps);
        return vtkSmartPointer<vtkRenderPass>(ao.Get());
      };
      methods.push_back(m);
    }
  }
  // Half resolution: High for each method with presets, and Horizon Low (the
  // fastest candidate).
  std::vector<std::pair<int, int>> halves; // (method, quality)
  for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
  {
    if (vtkPostFXSSAOPass::GetMethodUsesQuality(method))
    {
      halves.emplace_back(method, vtkPostFXSSAOPass::High);
    }
  }
  halves.emplace_back(vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::Low);
  for (const auto& half : halves)
  {
    const int method = half.first, quality = half.second;
    Method m;
    m.Name = vtkPostFXSSAOPass::GetMethodName(method);
    m.Preset = quality == vtkPostFXSSAOPass::Low ? "Low-half" : "High-half";
    m.Params = "half resolution;blur=1";
    m.Make = [method, quality](vtkRenderPass* steps, double radius) {
      vtkNew<vtkPostFXSSAOPass> ao;
      ao->SetMethod(method);
      ao->SetQuality(quality);
      ao->SetHalfResolution(true);
      ao->SetRadius(radius);
      ao->ReuseUnchangedOcclusionOff(); // as above: every timed frame computes
      ao->SetDelegatePass(steps);
      return vtkSmartPointer<vtkRenderPass>(ao.Get());
    };
    methods.push_back(m);
  }
  for (int kernel : { 32, 64, 128, 256 })
  {
    Method m;
    m.Name = "vtkSSAOPass";
    m.Preset = "k" + std::to_string(kernel);
    m.Params = "kernel=" + std::to_string(kernel) + ";blur=1;bias=0.01";
    m.Make = [kernel](vtkRenderPass* steps, double radius) {
      vtkNew<vtkSSAOPass> ao;
      ao->SetKernelSize(kernel);
      ao->SetBlur(true);
      ao->SetRadius(radius);
      ao->SetDelegatePass(steps);
      return vtkSmartPointer<vtkRenderPass>(ao.Get());
    };
    methods.push_back(m);
  }
  Method floor;
  floor.Name = "GBufferReadFloor";
  floor.Preset = "-";
  floor.Params = "reads color+depth+normal once";
  floor.HasOcclusion = false;
  floor.Make = [](vtkRenderPass* steps, double) {
    vtkNew<PostFXFloorPass> pass;
    pass->SetDelegatePass(steps);
    return vtkSmartPointer<vtkRenderPass>(pass.Get());
  };
  methods.push_back(floor);
  return methods;
}

struct Scene
{
  std::string Name;
  vtkSmartPointer<vtkRenderer> Renderer;
  double Radius = 0.0;
  long Triangles = 0;
};

// Apply `change` to every actor of `renderer`.
void ForEachActor(vtkRenderer* renderer, const std::function<void(vtkActor*)>& change)
{
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor())
  {
    change(actor);
  }
}

long CountTriangles(vtkRenderer* renderer)
{
  long count = 0;
  ForEachActor(renderer, [&count](vtkActor* actor) {
    if (auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper()))
    {
      mapper->Update();
      if (vtkPolyData* pd = mapper->GetInput())
      {
        count += pd->GetNumberOfPolys() + pd->GetNumberOfStrips();
      }
    }
  });
  return count;
}

std::vector<Scene> Scenes(const Settings& settings)
{
  std::vector<Scene> scenes;
  {
    Scene s;
    s.Name = "default";
    s.Renderer = vtkSmartPointer<vtkRenderer>::New();
    s.Radius = PostFXDemo::BuildDefaultScene(s.Renderer);
    scenes.push_back(s);
  }
  if (settings.Quick)
  {
    return scenes;
  }
  struct MeshScene
  {
    const char* Name;
    const char* File;
    int Up;
  };
  for (const MeshScene& m : { MeshScene{ "bunny", "meshes/bunny.ply", 1 },
         MeshScene{ "horse", "meshes/horse.vtp", 2 }, MeshScene{ "human", "meshes/Human.vtp", 2 } })
  {
    std::string problem;
    vtkSmartPointer<vtkPolyData> mesh = PostFXDemo::ReadMesh(settings.Data + "/" + m.File, problem);
    if (!mesh)
    {
      std::cerr << "postfx-bench: skipping " << m.Name << " (" << problem << ")\n";
      continue;
    }
    Scene s;
    s.Name = m.Name;
    s.Renderer = vtkSmartPointer<vtkRenderer>::New();
    s.Radius = PostFXDemo::BuildMeshScene(s.Renderer, mesh, m.Up);
    scenes.push_back(s);
  }
  return scenes;
}

// A floor and one sphere of about `triangles` triangles, for the scaling sweep.
Scene TriangleScene(long triangles)
{
  Scene s;
  s.Name = "sphere-" + std::to_string(triangles);
  vtkNew<vtkSphereSource> sphere;
  const int resolution = std::max(8, static_cast<int>(std::sqrt(triangles / 2.0)));
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->SetRadius(1.0);
  sphere->SetCenter(0, 1, 0);
  sphere->Update();
  s.Renderer = vtkSmartPointer<vtkRenderer>::New();
  s.Radius = PostFXDemo::BuildMeshScene(s.Renderer, sphere->GetOutput(), 1);
  return s;
}

struct Timing
{
  double GPUMedian = NaN, GPUMin = NaN, CPUMedian = NaN, CPUMin = NaN, FrameMedian = NaN;
};

double Median(std::vector<double> v)
{
  if (v.empty())
  {
    return NaN;
  }
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double Min(const std::vector<double>& v)
{
  return v.empty() ? NaN : *std::min_element(v.begin(), v.end());
}

// Interleave frames with and without the AO pass; AO time = difference.
Timing Time(vtkRenderWindow* window, PostFXTimedPass* timed, vtkRenderPass* plain,
  vtkRenderPass* withAO, const Settings& settings)
{
  std::vector<double> gpuPlain, gpuAO, cpuPlain, cpuAO;
  for (int i = 0; i < settings.WarmUp + settings.Repetitions; ++i)
  {
    timed->SetDelegatePass(plain);
    window->Render();
    const double gp = timed->GetLastGPUMilliseconds(), cp = timed->GetLastCPUMilliseconds();
    timed->SetDelegatePass(withAO);
    window->Render();
    if (i >= settings.WarmUp)
    {
      gpuPlain.push_back(gp);
      cpuPlain.push_back(cp);
      gpuAO.push_back(timed->GetLastGPUMilliseconds());
      cpuAO.push_back(timed->GetLastCPUMilliseconds());
    }
  }
  // The median of the paired differences: each AO frame against the plain
  // frame just before it, so that the machine's drift between pairs cancels.
  auto pairedMedian = [](const std::vector<double>& withAO, const std::vector<double>& without) {
    std::vector<double> differences(withAO.size());
    for (size_t i = 0; i < withAO.size(); ++i)
    {
      differences[i] = withAO[i] - without[i];
    }
    return Median(differences);
  };
  Timing t;
  t.GPUMedian = pairedMedian(gpuAO, gpuPlain);
  t.GPUMin = Min(gpuAO) - Min(gpuPlain);
  t.CPUMedian = pairedMedian(cpuAO, cpuPlain);
  t.CPUMin = Min(cpuAO) - Min(cpuPlain);
  t.FrameMedian = Median(cpuAO);
  return t;
}

// RGB of the window as floats.
vtkSmartPointer<vtkFloatArray> ReadColor(vtkRenderWindow* window)
{
  vtkNew<vtkFloatArray> pixels;
  const int* size = window->GetSize();
  window->GetRGBAPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  return pixels;
}

vtkSmartPointer<vtkImageData> ScalarImage(int width, int height, vtkDataArray* values)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(values);
  return image;
}

// vtkSSAOPass has no AO output: occlusion = 1 - composite / plain on lit pixels.
vtkSmartPointer<vtkFloatArray> OcclusionFromRatio(vtkFloatArray* composite, vtkFloatArray* plain)
{
  vtkNew<vtkFloatArray> occlusion;
  const vtkIdType n = plain->GetNumberOfTuples();
  occlusion->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double ratio = 0.0;
    int channels = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double p = plain->GetComponent(i, c);
      if (p > 0.02)
      {
        ratio += composite->GetComponent(i, c) / p;
        ++channels;
      }
    }
    occlusion->SetValue(i, channels ? static_cast<float>(1.0 - std::min(1.0, ratio / channels)) : 0.f);
  }
  return occlusion;
}

struct Row
{
  std::string Scene, Method, Preset, Params;
  int Width = 0, Height = 0;
  long Triangles = 0;
  Timing T;
  double RMSE = NaN, MAE = NaN, MaxError = NaN, PSNR = NaN, SSIM = NaN;
  int ReferenceRays = 0;
};

std::string Number(double v)
{
  if (!std::isfinite(v))
  {
    return std::isinf(v) ? "inf" : "nan";
  }
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

void WriteCSV(const std::string& path, const std::vector<Row>& rows)
{
  std::ofstream csv(path);
  csv << "scene,method,preset,params,width,height,ao_ms_median,ao_ms_min,rmse,ssim,"
         "gpu_ms_median,gpu_ms_min,frame_ms_median,triangles,mae,max_error,psnr,reference_rays\n";
  for (const Row& r : rows)
  {
    csv << r.Scene << ',' << r.Method << ',' << r.Preset << ",\"" << r.Params << "\"," << r.Width
        << ',' << r.Height << ',' << Number(r.T.CPUMedian) << ',' << Number(r.T.CPUMin) << ','
        << Number(r.RMSE) << ',' << Number(r.SSIM) << ',' << Number(r.T.GPUMedian) << ','
        << Number(r.T.GPUMin) << ',' << Number(r.T.FrameMedian) << ',' << r.Triangles << ','
        << Number(r.MAE) << ',' << Number(r.MaxError) << ',' << Number(r.PSNR) << ','
        << r.ReferenceRays << '\n';
  }
}

// What a scene's AO is compared with: the ray-traced reference at the error
// size, the pixels compared, and the plain render (for vtkSSAOPass's ratio).
struct Comparison
{
  vtkSmartPointer<vtkImageData> Reference; // occlusion as scalars
  vtkSmartPointer<vtkImageData> Mask;
  vtkSmartPointer<vtkFloatArray> Plain;
};

// Renders the scene plainly through `steps` (the window must hold the
// scene's renderer, at the error size) and traces the reference with `rays`
// rays per pixel.
Comparison Compare(vtkRenderWindow* window, Scene& scene, vtkRenderPass* steps,
  const Settings& settings, int rays)
{
  const int w = settings.ErrorWidth, h = settings.ErrorHeight;
  scene.Renderer->SetPass(steps);
  window->Render(); // sets up camera clipping range as the GPU sees it
  Comparison c;
  c.Plain = ReadColor(window);

  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkPostFXReferenceAO> reference;
  reference->SetRenderer(scene.Renderer);
  reference->SetImageSize(w, h);
  reference->SetRadius(scene.Radius);
  reference->SetRaysPerPixel(rays);
  reference->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "  reference " << w << "x" << h << " x " << rays << " rays: " << std::fixed
            << std::setprecision(1) << seconds << " s\n";
  vtkImageData* referenceImage = reference->GetOutput();
  if (settings.Images)
  {
    vtkNew<vtkFloatArray> values;
    values->DeepCopy(referenceImage->GetPointData()->GetArray("Occlusion"));
    std::string imageError;
    PostFXDemo::WriteGrayImage(values->GetPointer(0), w, h, true,
      settings.Output + "/ao-" + scene.Name + "-reference.png", imageError);
  }
  vtkDataArray* covered = referenceImage->GetPointData()->GetArray("Covered");

  // Compared pixels: covered by the reference and lit in the plain render
  // (vtkSSAOPass's AO is only readable where there is light to darken).
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetNumberOfTuples(w * h);
  for (vtkIdType i = 0; i < w * h; ++i)
  {
    const double luminance =
      c.Plain->GetComponent(i, 0) + c.Plain->GetComponent(i, 1) + c.Plain->GetComponent(i, 2);
    mask->SetValue(i, covered && covered->GetComponent(i, 0) > 0 && luminance > 0.06 ? 1 : 0);
  }
  c.Mask = ScalarImage(w, h, mask);
  c.Reference = ScalarImage(w, h, referenceImage->GetPointData()->GetArray("Occlusion"));
  return c;
}

// RMSE and SSIM of `occlusion` against the comparison's reference.
vtkSmartPointer<vtkPostFXImageError> ErrorOf(vtkImageData* occlusion, const Comparison& c)
{
  vtkNew<vtkPostFXImageError> error;
  error->SetInputData(occlusion);
  error->SetReferenceData(c.Reference);
  error->SetMaskData(c.Mask);
  error->Update();
  return error.Get();
}

// Each method's error against the scene's reference.
void MeasureErrors(vtkRenderWindow* window, Scene& scene, const std::vector<Method>& methods,
  const Settings& settings, std::map<std::string, Row>& errors)
{
  const int w = settings.ErrorWidth, h = settings.ErrorHeight;
  window->SetSize(w, h);
  window->AddRenderer(scene.Renderer);
  vtkNew<vtkRenderStepsPass> steps;
  const Comparison comparison = Compare(window, scene, steps, settings, settings.ReferenceRays);
  std::string imageError;

  for (const Method& method : methods)
  {
    if (!method.HasOcclusion)
    {
      continue;
    }
    vtkSmartPointer<vtkRenderPass> chain = method.Make(steps, scene.Radius);
    scene.Renderer->SetPass(chain);
    window->Render();
    vtkNew<vtkImageData> occlusion;
    if (auto* ours = vtkPostFXSSAOPass::SafeDownCast(chain))
    {
      ours->ReadOcclusion(occlusion);
    }
    else
    {
      occlusion->DeepCopy(
        ScalarImage(w, h, OcclusionFromRatio(ReadColor(window), comparison.Plain)));
    }
    if (settings.Images)
    {
      vtkNew<vtkFloatArray> values;
      values->DeepCopy(occlusion->GetPointData()->GetScalars());
      std::string name = method.Name + "-" + method.Preset +
        (method.Params.find("blur=0") != std::string::npos ? "-noblur" : "");
      PostFXDemo::WriteGrayImage(values->GetPointer(0), w, h, true,
        settings.Output + "/ao-" + scene.Name + "-" + name + ".png", imageError);
    }
    vtkSmartPointer<vtkPostFXImageError> error = ErrorOf(occlusion, comparison);
    Row& r = errors[method.Name + "|" + method.Preset + "|" + method.Params];
    r.RMSE = error->GetRMSE();
    r.MAE = error->GetMeanAbsoluteError();
    r.MaxError = error->GetMaxError();
    r.PSNR = error->GetPSNR();
    r.SSIM = error->GetSSIM();
    r.ReferenceRays = settings.ReferenceRays;
    std::cout << "  " << std::left << std::setw(12) << method.Name << std::setw(6) << method.Preset
              << std::setw(22) << method.Params << " rmse " << std::setprecision(4) << r.RMSE
              << "  ssim " << r.SSIM << "\n";
    scene.Renderer->SetPass(nullptr);
    chain->ReleaseGraphicsResources(window);
  }
  scene.Renderer->SetPass(nullptr);
  steps->ReleaseGraphicsResources(window);
  window->RemoveRenderer(scene.Renderer);
}

// Time every method at every resolution (and attach the errors measured at
// the error resolution to the rows of the same size).
void MeasureTimes(vtkRenderWindow* window, Scene& scene, const std::vector<Method>& methods,
  const Settings& settings, const std::vector<int>& resolutions,
  const std::map<std::string, Row>& errors, std::vector<Row>& rows)
{
  window->AddRenderer(scene.Renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<PostFXTimedPass> timed;
  scene.Renderer->SetPass(timed);
  scene.Triangles = CountTriangles(scene.Renderer);

  for (int resolution : resolutions)
  {
    // Timing images keep the error image's aspect ratio.
    const int w = resolution;
    const int h = resolution * settings.ErrorHeight / settings.ErrorWidth;
    window->SetSize(w, h);
    // Settle first: right after the error measurement (and a resize) the
    // plain frames of the first configuration timed ran up to 2x slower
    // (19 ms against 9.5 ms on the default scene), even after a dozen plain
    // frames alone, which made its AO time read low (Horizon Low 9.3 ms
    // where it is 22-24). So the first configuration is timed once more
    // beforehand and that timing discarded.
    if (!methods.empty())
    {
      vtkSmartPointer<vtkRenderPass> chain = methods.front().Make(steps, scene.Radius);
      Time(window, timed, steps, chain, settings);
      timed->SetDelegatePass(nullptr);
      chain->ReleaseGraphicsResources(window);
    }
    for (const Method& method : methods)
    {
      vtkSmartPointer<vtkRenderPass> chain = method.Make(steps, scene.Radius);
      Row r;
      auto found = errors.find(method.Name + "|" + method.Preset + "|" + method.Params);
      if (found != errors.end() && w == settings.ErrorWidth && h == settings.ErrorHeight)
      {
        r = found->second;
      }
      r.Scene = scene.Name;
      r.Method = method.Name;
      r.Preset = method.Preset;
      r.Params = method.Params;
      r.Width = w;
      r.Height = h;
      r.Triangles = scene.Triangles;
      r.T = Time(window, timed, steps, chain, settings);
      std::cout << "  " << scene.Name << " " << w << "x" << h << " " << std::left << std::setw(17)
                << method.Name << std::setw(6) << method.Preset << " AO " << std::fixed
                << std::setprecision(2) << r.T.CPUMedian << " ms (fenced median), "
                << r.T.GPUMedian << " ms (GL timer)\n";
      rows.push_back(r);
      timed->SetDelegatePass(nullptr);
      chain->ReleaseGraphicsResources(window);
    }
  }
  scene.Renderer->SetPass(nullptr);
  timed->ReleaseGraphicsResources(window);
  steps->ReleaseGraphicsResources(window);
  window->RemoveRenderer(scene.Renderer);
}

std::string Label(const Row& r)
{
  return r.Method + " " + r.Preset + (r.Params.find("blur=0") != std::string::npos ? " no blur" : "");
}

// Time against error for one scene, with the Pareto front (no configuration
// both faster and more accurate) dashed.
void ParetoChart(const std::string& dir, const std::string& scene, const std::vector<Row>& rows,
  const Settings& settings)
{
  std::vector<const Row*> points;
  for (const Row& r : rows)
  {
    if (r.Scene == scene && r.Width == settings.ErrorWidth && std::isfinite(r.RMSE))
    {
      points.push_back(&r);
    }
  }
  std::vector<PostFXBench::Series> series;
  for (const Row* r : points)
  {
    series.push_back({ Label(*r), { std::max(r->T.CPUMedian, 0.1) }, { r->RMSE }, false, false });
  }
  std::vector<const Row*> front;
  for (const Row* r : points)
  {
    bool dominated = false;
    for (const Row* o : points)
    {
      dominated |= o != r && o->T.CPUMedian <= r->T.CPUMedian && o->RMSE <= r->RMSE &&
        (o->T.CPUMedian < r->T.CPUMedian || o->RMSE < r->RMSE);
    }
    if (!dominated)
    {
      front.push_back(r);
    }
  }
  std::sort(front.begin(), front.end(),
    [](const Row* a, const Row* b) { return a->T.CPUMedian < b->T.CPUMedian; });
  PostFXBench::Series frontSeries{ "Pareto front", {}, {}, true, true };
  for (const Row* r : front)
  {
    frontSeries.X.push_back(std::max(r->T.CPUMedian, 0.1));
    frontSeries.Y.push_back(r->RMSE);
  }
  series.push_back(frontSeries);
  PostFXBench::ChartSpec spec;
  spec.Title = "AO time vs error, scene '" + scene + "', " + std::to_string(settings.ErrorWidth) +
    "x" + std::to_string(settings.ErrorHeight);
  spec.XLabel = "AO time, ms (glFinish-fenced median)";
  spec.YLabel = "RMSE of occlusion vs ray-traced reference";
  spec.LogX = true;
  std::string error;
  if (!PostFXBench::WriteChart(dir + "/pareto-" + scene + ".png", spec, series, error))
  {
    std::cerr << "postfx-bench: " << error << "\n";
  }
}

void ScalingChart(const std::string& path, const std::string& title, const std::string& xLabel,
  const std::vector<Row>& rows, const std::function<bool(const Row&)>& select,
  const std::function<double(const Row&)>& x, bool logX)
{
  std::map<std::string, PostFXBench::Series> byMethod;
  for (const Row& r : rows)
  {
    if (!select(r))
    {
      continue;
    }
    PostFXBench::Series& s = byMethod[Label(r)];
    s.Name = Label(r);
    s.Line = true;
    s.X.push_back(x(r));
    s.Y.push_back(std::max(r.T.CPUMedian, 0.1));
  }
  std::vector<PostFXBench::Series> series;
  for (auto& entry : byMethod)
  {
    series.push_back(entry.second);
  }
  PostFXBench::ChartSpec spec;
  spec.Title = title;
  spec.XLabel = xLabel;
  spec.YLabel = "AO time, ms (fenced median)";
  spec.LogX = logX;
  spec.LogY = true;
  std::string error;
  if (!PostFXBench::WriteChart(path, spec, series, error))
  {
    std::cerr << "postfx-bench: " << error << "\n";
  }
}

// ---------------------------------------------------------------------------
// Progressive mode: error against the number of frames averaged.
struct ProgressiveRow
{
  std::string Scene, Method, Preset;
  bool Blur = true;
  int Frame = 0;       // frames rendered since the view stopped changing
  int Accumulated = 0; // GetNumberOfAccumulatedFrames() after it
  double RMSE = NaN, SSIM = NaN;
  double Noise = NaN; // RMS distance to the same configuration's converged average
};

// Each method (seed methods, Hemisphere and Horizon at High), blur on and
// off, in progressive mode over settings.ProgressiveFrames still frames: the
// error against the reference, and the noise left (the distance to the
// average of twice as many frames, which the average converges to).
void MeasureProgressive(vtkRenderWindow* window, Scene& scene, const Settings& settings,
  std::vector<ProgressiveRow>& rows)
{
  const int w = settings.ErrorWidth, h = settings.ErrorHeight;
  window->SetSize(w, h);
  window->AddRenderer(scene.Renderer);
  vtkNew<vtkRenderStepsPass> steps;
  const Comparison comparison =
    Compare(window, scene, steps, settings, settings.ProgressiveReferenceRays);
  for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
  {
    for (bool blur : { true, false })
    {
      vtkNew<vtkPostFXSSAOPass> ao;
      ao->SetMethod(method);
      ao->SetQuality(vtkPostFXSSAOPass::High);
      ao->SetBlur(blur);
      ao->SetRadius(scene.Radius);
      ao->ProgressiveOn();
      ao->SetMaximumAccumulatedFrames(2 * settings.ProgressiveFrames);
      ao->SetDelegatePass(steps);
      scene.Renderer->SetPass(ao);
      ProgressiveRow r;
      r.Scene = scene.Name;
      r.Method = vtkPostFXSSAOPass::GetMethodName(method);
      r.Preset = vtkPostFXSSAOPass::GetMethodUsesQuality(method) ? "High" : "seed";
      r.Blur = blur;
      std::vector<vtkSmartPointer<vtkImageData>> averages;
      for (int frame = 1; frame <= 2 * settings.ProgressiveFrames; ++frame)
      {
        window->Render();
        vtkNew<vtkImageData> occlusion;
        ao->ReadOcclusion(occlusion);
        if (frame > settings.ProgressiveFrames)
        {
          continue;
        }
        averages.push_back(occlusion);
        vtkSmartPointer<vtkPostFXImageError> error = ErrorOf(occlusion, comparison);
        r.Frame = frame;
        r.Accumulated = ao->GetNumberOfAccumulatedFrames();
        r.RMSE = error->GetRMSE();
        r.SSIM = error->GetSSIM();
        rows.push_back(r);
      }
      vtkNew<vtkImageData> converged;
      ao->ReadOcclusion(converged);
      Comparison own = comparison;
      own.Reference = converged;
      for (int frame = 1; frame <= settings.ProgressiveFrames; ++frame)
      {
        rows[rows.size() - settings.ProgressiveFrames + frame - 1].Noise =
          ErrorOf(averages[frame - 1], own)->GetRMSE();
      }
      const ProgressiveRow& first = rows[rows.size() - settings.ProgressiveFrames];
      const ProgressiveRow& last = rows.back();
      std::cout << "  " << std::left << std::setw(11) << r.Method << (blur ? "blur    " : "no blur ")
                << "rmse " << std::setprecision(4) << first.RMSE << " (1 frame) -> " << last.RMSE
                << " (" << last.Accumulated << " frames); noise " << first.Noise << " -> "
                << last.Noise << "\n";
      scene.Renderer->SetPass(nullptr);
      ao->ReleaseGraphicsResources(window);
    }
  }
  steps->ReleaseGraphicsResources(window);
  window->RemoveRenderer(scene.Renderer);
}

void WriteProgressiveCSV(const std::string& path, const std::vector<ProgressiveRow>& rows)
{
  std::ofstream csv(path);
  csv << "scene,method,preset,blur,frame,accumulated,rmse,ssim,noise\n";
  for (const ProgressiveRow& r : rows)
  {
    csv << r.Scene << ',' << r.Method << ',' << r.Preset << ',' << (r.Blur ? 1 : 0) << ','
        << r.Frame << ',' << r.Accumulated << ',' << Number(r.RMSE) << ',' << Number(r.SSIM) << ','
        << Number(r.Noise) << '\n';
  }
}

// One line per configuration of `scene`: `y` against the frames averaged.
void ProgressiveChart(const std::string& path, const std::string& scene,
  const std::vector<ProgressiveRow>& rows, const std::string& title, const std::string& yLabel,
  const std::function<double(const ProgressiveRow&)>& y)
{
  std::map<std::string, PostFXBench::Series> byConfiguration;
  for (const ProgressiveRow& r : rows)
  {
    if (r.Scene != scene)
    {
      continue;
    }
    const std::string name = r.Method + " " + r.Preset + (r.Blur ? "" : " no blur");
    PostFXBench::Series& s = byConfiguration[name];
    s.Name = name;
    s.Line = true;
    s.X.push_back(r.Frame);
    s.Y.push_back(y(r));
  }
  std::vector<PostFXBench::Series> series;
  for (auto& entry : byConfiguration)
  {
    series.push_back(entry.second);
  }
  PostFXBench::ChartSpec spec;
  spec.Title = title;
  spec.XLabel = "frames averaged";
  spec.YLabel = yLabel;
  spec.LogX = true;
  spec.LogY = true;
  std::string error;
  if (!PostFXBench::WriteChart(path, spec, series, error))
  {
    std::cerr << "postfx-bench: " << error << "\n";
  }
}

void ProgressiveCharts(const std::string& dir, const std::string& scene,
  const std::vector<ProgressiveRow>& rows, const Settings& settings)
{
  const std::string size =
    std::to_string(settings.ErrorWidth) + "x" + std::to_string(settings.ErrorHeight);
  ProgressiveChart(dir + "/progressive-" + scene + ".png", scene, rows,
    "Progressive AO: error vs frames averaged, scene '" + scene + "', " + size,
    "RMSE vs ray-traced reference (" + std::to_string(settings.ProgressiveReferenceRays) +
      " rays)",
    [](const ProgressiveRow& r) { return r.RMSE; });
  ProgressiveChart(dir + "/progressive-noise-" + scene + ".png", scene, rows,
    "Progressive AO: noise left vs frames averaged, scene '" + scene + "', " + size,
    "RMS distance to the " + std::to_string(2 * settings.ProgressiveFrames) + "-frame average",
    [](const ProgressiveRow& r) { return std::max(r.Noise, 1e-5); });
}

// ---------------------------------------------------------------------------
// Effects and skipping (bloom methods, work skipped, the price of capturing).
struct EffectRow
{
  std::string Measure, Config, Baseline;
  int Width = 0, Height = 0;
  double Median = NaN, Min = NaN, BaselineMedian = NaN, Extra = NaN;
  std::string ExtraName;
};

// Fenced frame times (median, min) of `pass`, warmed up.
std::pair<double, double> FrameTime(vtkRenderWindow* window, PostFXTimedPass* timed,
  vtkRenderPass* pass, const Settings& settings, const std::function<void()>& beforeFrame = nullptr)
{
  std::vector<double> gpu;
  timed->SetDelegatePass(pass);
  for (int i = 0; i < settings.WarmUp + settings.Repetitions; ++i)
  {
    if (beforeFrame)
    {
      beforeFrame();
    }
    window->Render();
    if (i >= settings.WarmUp)
    {
      gpu.push_back(timed->GetLastCPUMilliseconds());
    }
  }
  timed->SetDelegatePass(nullptr);
  return { Median(gpu), Min(gpu) };
}

// How far a bloom spreads: the diameter (pixels) of the disc about a 4x4
// block of HDR light that holds 90% of the light the bloom adds. (A width at a
// fraction of the peak would say little: an energy-conserving chain puts its
// widest levels at a low amplitude.) The block's own pixels are left out.
double SpreadWidth(vtkRenderWindow* window, vtkRenderer* renderer, vtkRenderPass* bloom,
  vtkRenderPass* plain)
{
  const int* size = window->GetSize();
  renderer->SetPass(plain);
  window->Render();
  vtkSmartPointer<vtkFloatArray> before = ReadColor(window);
  renderer->SetPass(bloom);
  window->Render();
  vtkSmartPointer<vtkFloatArray> after = ReadColor(window);
  renderer->SetPass(nullptr);
  const double cx = 0.5 * size[0], cy = 0.5 * size[1];
  std::vector<std::pair<double, double>> light; // (distance, added light)
  double total = 0.0;
  for (int y = 0; y < size[1]; ++y)
  {
    for (int x = 0; x < size[0]; ++x)
    {
      const vtkIdType i = static_cast<vtkIdType>(y) * size[0] + x;
      const double added = after->GetComponent(i, 1) - before->GetComponent(i, 1);
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      if (added > 0.0 && d > 2.5)
      {
        light.emplace_back(d, added);
        total += added;
      }
    }
  }
  std::sort(light.begin(), light.end());
  double sum = 0.0;
  for (const auto& entry : light)
  {
    sum += entry.second;
    if (sum >= 0.9 * total)
    {
      return 2.0 * entry.first;
    }
  }
  return 0.0;
}

// A pass that draws a 4x4 block of value 20 at the centre of a black target.
class BlockPass : public vtkRenderPass
{
public:
  static BlockPass* New();
  vtkTypeMacro(BlockPass, vtkRenderPass);
  void Render(const vtkRenderState* s) override
  {
    int w = 0, h = 0;
    if (auto* fbo = vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer()))
    {
      fbo->GetLastSize(w, h);
    }
    else
    {
      s->GetRenderer()->GetTiledSize(&w, &h);
    }
    vtkOpenGLState* ostate =
      static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow())->GetState();
    vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglScissor boxSaver(ostate);
    vtkOpenGLState::ScopedglClearColor colorSaver(ostate);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    ostate->vtkglScissor(0, 0, w, h);
    ostate->vtkglClearColor(0.f, 0.f, 0.f, 1.f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ostate->vtkglScissor(w / 2 - 2, h / 2 - 2, 4, 4);
    ostate->vtkglClearColor(20.f, 20.f, 20.f, 1.f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    this->NumberOfRenderedProps = 1;
  }
};
vtkStandardNewMacro(BlockPass);

std::vector<EffectRow> MeasureEffects(vtkRenderWindow* window, const Settings& settings)
{
  std::vector<EffectRow> rows;
  const int w = settings.Quick ? 320 : 1920, h = settings.Quick ? 180 : 1080;
  window->SetSize(w, h);
  vtkNew<PostFXTimedPass> timed;

  auto add = [&](const std::string& measure, const std::string& config, const std::string& baseline,
               std::pair<double, double> t, double baselineMedian, double extra = NaN,
               const std::string& extraName = "") {
    EffectRow r{ measure, config, baseline, w, h, t.first, t.second, baselineMedian, extra, extraName };
    std::cout << "  " << std::left << std::setw(26) << measure << std::setw(34) << config
              << std::fixed << std::setprecision(2) << t.first << " ms vs " << baselineMedian
              << " ms (" << baseline << "), ratio " << std::setprecision(3)
              << t.first / baselineMedian;
    if (std::isfinite(extra))
    {
      std::cout << ", " << extraName << " " << extra;
    }
    std::cout << "\n";
    rows.push_back(r);
  };

  // The price of capturing: G-buffer render + copy (without and with the
  // normal target), against rendering straight to the window.
  auto capturePrice = [&](const std::string& measure, vtkRenderer* renderer, vtkRenderPass* steps) {
    vtkNew<PostFXFloorPass> captureOnly;
    captureOnly->ReadNormals = false;
    captureOnly->SetDelegatePass(steps);
    vtkNew<PostFXFloorPass> captureNormals;
    captureNormals->SetDelegatePass(steps);
    const auto plain = FrameTime(window, timed, steps, settings);
    const auto capture = FrameTime(window, timed, captureOnly, settings);
    const auto withNormals = FrameTime(window, timed, captureNormals, settings);
    const double triangles = CountTriangles(renderer);
    add(measure, "capture + copy", "straight to window", capture, plain.first, triangles, "triangles");
    add(measure, "capture with normals + copy", "straight to window", withNormals, plain.first,
      triangles, "triangles");
    captureOnly->ReleaseGraphicsResources(window);
    captureNormals->ReleaseGraphicsResources(window);
  };

  // 1. Bloom methods on the default scene, and how far each spreads.
  {
    vtkNew<vtkRenderer> renderer;
    PostFXDemo::BuildDefaultScene(renderer);
    window->AddRenderer(renderer);
    renderer->SetPass(timed);
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkPostFXBloomPass> seed, mip;
    seed->SetMethodToSeed();
    seed->SetDelegatePass(steps);
    mip->SetDelegatePass(steps);
    const auto plain = FrameTime(window, timed, steps, settings);
    const auto seedTime = FrameTime(window, timed, seed, settings);
    const auto mipTime = FrameTime(window, timed, mip, settings);
    renderer->SetPass(nullptr);
    vtkNew<BlockPass> block;
    vtkNew<vtkPostFXBloomPass> seedOnBlock, mipOnBlock;
    seedOnBlock->SetMethodToSeed();
    seedOnBlock->SetDelegatePass(block);
    mipOnBlock->SetDelegatePass(block);
    const double seedSpread = SpreadWidth(window, renderer, seedOnBlock, block);
    const double mipSpread = SpreadWidth(window, renderer, mipOnBlock, block);
    add("bloom cost (added)", "Seed", "plain", { seedTime.first - plain.first, seedTime.second - plain.second },
      plain.first, seedSpread, "spread_px");
    add("bloom cost (added)", "MipChain", "plain", { mipTime.first - plain.first, mipTime.second - plain.second },
      plain.first, mipSpread, "spread_px");
    add("MipChain vs Seed", "MipChain bloom cost", "Seed bloom cost",
      { mipTime.first - plain.first, mipTime.second - plain.second }, seedTime.first - plain.first,
      mipSpread / std::max(seedSpread, 1.0), "spread_ratio");
    for (vtkRenderPass* p : { static_cast<vtkRenderPass*>(seed), static_cast<vtkRenderPass*>(mip),
           static_cast<vtkRenderPass*>(seedOnBlock), static_cast<vtkRenderPass*>(mipOnBlock) })
    {
      p->ReleaseGraphicsResources(window);
    }
    window->RemoveRenderer(renderer);
  }

  // 2. Enabled effects with nothing to do, and unchanged frames.
  {
    vtkNew<vtkRenderer> renderer;
    const double radius = PostFXDemo::BuildDefaultScene(renderer);
    // Nothing bright: the lamp is the only HDR object; make it ordinary.
    ForEachActor(renderer, [](vtkActor* actor) {
      if (actor->GetProperty()->GetColor()[0] > 1.0)
      {
        actor->GetProperty()->SetColor(0.9, 0.8, 0.6);
      }
    });
    window->AddRenderer(renderer);
    renderer->SetPass(timed);
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkPostFXSSAOPass> ao;
    ao->SetRadius(radius);
    ao->SetDelegatePass(steps);
    ao->ReuseUnchangedOcclusionOff();
    vtkNew<vtkPostFXBloomPass> bloom;
    bloom->SetDelegatePass(ao);
    // Nothing above the threshold: a hard knee at 2 (lit highlights stay below).
    bloom->SetThreshold(2.0);
    bloom->SetKnee(0.0);
    const auto aoOnly = FrameTime(window, timed, ao, settings);
    const auto aoBloom = FrameTime(window, timed, bloom, settings);
    bloom->CollectStatistics();
    add("bloom on, nothing bright", "AO+MipChain (chain skipped " +
        std::to_string(bloom->GetNumberOfSkippedChains()) + "/" +
        std::to_string(bloom->GetNumberOfCountedChains()) + ")",
      "AO only", aoBloom, aoOnly.first);

    const auto recomputed = FrameTime(window, timed, ao, settings);
    ao->ReuseUnchangedOcclusionOn();
    const auto reused = FrameTime(window, timed, ao, settings);
    add("unchanged frame", "AO reused", "AO recomputed", reused, recomputed.first);

    capturePrice("capture price, light scene", renderer, steps);
    bloom->ReleaseGraphicsResources(window);
    renderer->SetPass(nullptr);
    window->RemoveRenderer(renderer);
  }

  // 3. AO on with nothing opaque (a translucent-only scene).
  {
    vtkNew<vtkRenderer> renderer;
    const double radius = PostFXDemo::BuildDefaultScene(renderer);
    ForEachActor(renderer, [](vtkActor* actor) { actor->GetProperty()->SetOpacity(0.5); });
    window->AddRenderer(renderer);
    renderer->SetPass(timed);
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkPostFXSSAOPass> ao;
    ao->SetRadius(radius);
    ao->SetDelegatePass(steps);
    ao->ReuseUnchangedOcclusionOff();
    const auto plain = FrameTime(window, timed, steps, settings);
    const auto withAO = FrameTime(window, timed, ao, settings);
    add("AO on, nothing opaque", "AO (skipped " + std::to_string(ao->GetNumberOfSkippedOcclusions()) +
        " frames)", "no AO", withAO, plain.first);
    ao->ReleaseGraphicsResources(window);
    renderer->SetPass(nullptr);
    window->RemoveRenderer(renderer);
  }

  // 4. The price of capturing on a heavy scene.
  {
    Scene heavy = TriangleScene(settings.Quick ? 20000 : 2000000);
    window->AddRenderer(heavy.Renderer);
    heavy.Renderer->SetPass(timed);
    vtkNew<vtkRenderStepsPass> steps;
    capturePrice("capture price, heavy scene", heavy.Renderer, steps);
    heavy.Renderer->SetPass(nullptr);
    window->RemoveRenderer(heavy.Renderer);
  }
  return rows;
}

void WriteEffectsCSV(const std::string& path, const std::vector<EffectRow>& rows)
{
  std::ofstream csv(path);
  csv << "measure,config,baseline,width,height,ms_median,ms_min,baseline_ms_median,ratio,extra,extra_name\n";
  for (const EffectRow& r : rows)
  {
    csv << '"' << r.Measure << "\",\"" << r.Config << "\",\"" << r.Baseline << "\"," << r.Width << ','
        << r.Height << ',' << Number(r.Median) << ',' << Number(r.Min) << ','
        << Number(r.BaselineMedian) << ',' << Number(r.Median / r.BaselineMedian) << ','
        << Number(r.Extra) << ',' << r.ExtraName << '\n';
  }
}

int Usage(const std::string& problem)
{
  std::cerr << "postfx-bench: " << problem << "\n"
            << "usage: postfx-bench [--quick] [--images] [--effects-only | --progressive-only |\n"
               "                    --preset-search | --methods 'Method Preset,...'] --output DIR [--data DIR]\n"
               "       postfx-bench --list-methods\n";
  return 2;
}
}

int main(int argc, char* argv[])
{
  Settings settings;
  for (int i = 1; i < argc; ++i)
  {
    const std::string flag = argv[i];
    if (flag == "--list-methods")
    {
      for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
      {
        std::cout << vtkPostFXSSAOPass::GetMethodName(method) << "\n";
      }
      return 0;
    }
    else if (flag == "--quick")
    {
      settings.Quick = true;
    }
    else if (flag == "--images")
    {
      settings.Images = true;
    }
    else if (flag == "--effects-only")
    {
      settings.EffectsOnly = true;
    }
    else if (flag == "--progressive-only")
    {
      settings.ProgressiveOnly = true;
    }
    else if (flag == "--preset-search")
    {
      settings.PresetSearch = true;
    }
    else if (flag == "--methods" && i + 1 < argc)
    {
      std::stringstream list(argv[++i]);
      for (std::string name; std::getline(list, name, ',');)
      {
        settings.OnlyMethods.push_back(name);
      }
    }
    else if ((flag == "--output" || flag == "--data") && i + 1 < argc)
    {
      (flag == "--output" ? settings.Output : settings.Data) = argv[++i];
    }
    else
    {
      return Usage("bad argument '" + flag + "'");
    }
  }
  if (settings.Output.empty())
  {
    return Usage("--output DIR is required");
  }
  if (settings.Quick)
  {
    // A smoke test for CI: one scene, small images, few frames.
    settings.Resolutions = { 128, 256 };
    settings.WarmUp = 1;
    settings.Repetitions = 3;
    settings.ErrorWidth = 128;
    settings.ErrorHeight = 96;
    settings.ReferenceRays = 32;
    settings.TriangleCounts = { 1000, 10000 };
    settings.ProgressiveFrames = 4;
    settings.ProgressiveReferenceRays = 32;
  }
  std::error_code ec;
  std::filesystem::create_directories(settings.Output, ec);
  if (ec)
  {
    return Usage("cannot create '" + settings.Output + "': " + ec.message());
  }

  // One window for every measurement: VTK 9.1 under Xvfb runs out of X
  // connections when many offscreen windows are created in one process.
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  if (settings.ProgressiveOnly)
  {
    std::vector<ProgressiveRow> rows;
    std::vector<Scene> scenes = Scenes(settings);
    for (Scene& scene : scenes)
    {
      std::cout << "scene " << scene.Name << " (AO radius " << scene.Radius << "), progressive\n";
      MeasureProgressive(window, scene, settings, rows);
      ProgressiveCharts(settings.Output, scene.Name, rows, settings);
    }
    WriteProgressiveCSV(settings.Output + "/progressive.csv", rows);
    std::cout << "wrote " << settings.Output << "/progressive.csv and charts\n";
    return 0;
  }
  std::vector<Method> methods = settings.PresetSearch ? SearchMethods() : Methods();
  if (settings.PresetSearch)
  {
    settings.TriangleCounts.clear();
    settings.Resolutions = { settings.ErrorWidth };
  }
  if (!settings.OnlyMethods.empty())
  {
    const std::vector<std::string>& only = settings.OnlyMethods;
    methods.erase(std::remove_if(methods.begin(), methods.end(),
                    [&only](const Method& m) {
                      return std::find(only.begin(), only.end(), m.Name + " " + m.Preset) ==
                        only.end();
                    }),
      methods.end());
    settings.TriangleCounts.clear();
  }
  std::vector<Row> rows;
  std::vector<Scene> scenes = settings.EffectsOnly ? std::vector<Scene>() : Scenes(settings);
  for (Scene& scene : scenes)
  {
    std::cout << "scene " << scene.Name << " (AO radius " << scene.Radius << ")\n";
    std::map<std::string, Row> errors;
    MeasureErrors(window, scene, methods, settings, errors);
    // Full resolution sweep on the default scene; the error size elsewhere.
    std::vector<int> resolutions = { settings.ErrorWidth };
    if (scene.Name == "default")
    {
      resolutions = settings.Resolutions;
      if (std::find(resolutions.begin(), resolutions.end(), settings.ErrorWidth) == resolutions.end())
      {
        resolutions.insert(resolutions.begin(), settings.ErrorWidth);
      }
    }
    MeasureTimes(window, scene, methods, settings, resolutions, errors, rows);
  }

  // AO time against triangle count, at the error size (no error measured).
  std::vector<Method> scalingMethods;
  for (const Method& m : methods)
  {
    if ((m.Preset == "seed" && m.Params.find("blur=1") != std::string::npos) || m.Preset == "k32" ||
      m.Preset == "High" || m.Name == "GBufferReadFloor")
    {
      scalingMethods.push_back(m);
    }
  }
  for (long triangles : settings.EffectsOnly ? std::vector<long>() : settings.TriangleCounts)
  {
    Scene scene = TriangleScene(triangles);
    std::cout << "scene " << scene.Name << "\n";
    MeasureTimes(window, scene, scalingMethods, settings, { settings.ErrorWidth }, {}, rows);
  }

  if (!settings.EffectsOnly)
  {
    WriteCSV(settings.Output + "/results.csv", rows);
  }
  if (settings.OnlyMethods.empty() && !settings.PresetSearch)
  {
    std::cout << "effects and skipping\n";
    WriteEffectsCSV(settings.Output + "/effects.csv", MeasureEffects(window, settings));
  }
  for (const Scene& scene : scenes)
  {
    ParetoChart(settings.Output, scene.Name, rows, settings);
  }
  if (settings.EffectsOnly)
  {
    std::cout << "wrote " << settings.Output << "/effects.csv\n";
    return 0;
  }
  ScalingChart(settings.Output + "/scaling-pixels.png",
    "AO time vs pixel count (scene 'default')", "megapixels", rows,
    [](const Row& r) { return r.Scene == "default"; },
    [](const Row& r) { return r.Width * r.Height * 1e-6; }, true);
  ScalingChart(settings.Output + "/scaling-triangles.png",
    "AO time vs triangle count (" + std::to_string(settings.ErrorWidth) + "x" +
      std::to_string(settings.ErrorHeight) + ")",
    "triangles", rows, [](const Row& r) { return r.Scene.rfind("sphere-", 0) == 0; },
    [](const Row& r) { return static_cast<double>(r.Triangles); }, true);
  std::cout << "wrote " << settings.Output << "/results.csv"
            << (settings.OnlyMethods.empty() ? ", effects.csv" : "") << " and charts\n";
  return 0;
}
