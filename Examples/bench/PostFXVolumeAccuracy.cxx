#include "PostFXVolumeAccuracy.h"

#include "PostFXBenchTiming.h"
#include "PostFXCharts.h"
#include "PostFXImageWriter.h"
#include "PostFXTimedPass.h"
#include "PostFXVolumeReader.h"
#include "PostFXVolumeScene.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXImageError.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkPostFXStageTimer.h"
#include "vtkPostFXVolumeReferenceAO.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <vector>

namespace
{
using PostFXBench::VolumeAccuracySettings;

const int WarmUpFrames = 2;
const char* const QualityNames[] = { "Low", "Medium", "High", "Ultra" };

// A scene: a sample volume (or the procedural one), its transfer-function
// preset and which way z points on screen (as the volume tests show them).
struct VolumeCase
{
  const char* Name;
  const char* Path; // under the data folder; nullptr: ProceduralVolume()
  const char* Preset;
  int UpSign;
};
const VolumeCase Cases[] = {
  { "ct-head-bone", "volumes/headsq/quarter.1", "bone", -1 },
  { "mr-head-skin", "volumes/HeadMRVolume.mhd", "skin", 1 },
  { "carotid-bone", "volumes/carotid.vtk", "bone", 1 },
  { "hydrogen-ramp", "volumes/hydrogen.vti", "ramp", 1 },
  { "procedural-blobs", nullptr, "ramp", 1 },
};

// Held out from every tuning: 14 Gaussian blobs of varied sizes in a 64^3
// box, at positions from a fixed linear congruential sequence.
vtkSmartPointer<vtkImageData> ProceduralVolume()
{
  const int n = 64;
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_FLOAT, 1);
  std::uint32_t state = 12345u;
  auto next = [&state]() {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / 16777216.0;
  };
  struct Blob
  {
    double X, Y, Z, Width;
  };
  std::vector<Blob> blobs;
  for (int b = 0; b < 14; ++b)
  {
    blobs.push_back({ 12 + 40 * next(), 12 + 40 * next(), 12 + 40 * next(), 3.0 + 6.0 * next() });
  }
  auto* values = static_cast<float*>(image->GetScalarPointer());
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        double sum = 0.0;
        for (const Blob& b : blobs)
        {
          const double d2 = (i - b.X) * (i - b.X) + (j - b.Y) * (j - b.Y) + (k - b.Z) * (k - b.Z);
          sum += std::exp(-0.5 * d2 / (b.Width * b.Width));
        }
        values[(static_cast<size_t>(k) * n + j) * n + i] = static_cast<float>(sum);
      }
    }
  }
  return image;
}

// One float or byte array as the scalars of a width x height image.
vtkSmartPointer<vtkImageData> ScalarImage(int width, int height, vtkDataArray* values)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(values);
  return image;
}

// A reference image and the pixels it covers (its "Covered" array).
struct Reference
{
  vtkSmartPointer<vtkImageData> Occlusion;
  vtkSmartPointer<vtkImageData> Mask;
  double Seconds = 0.0;
  double IsoValue = 0.0;
  vtkIdType Covered = 0;
};

Reference TraceReference(vtkImageData* image, vtkVolume* volume, vtkCamera* camera, double radius,
  double threshold, double step, int estimator, const VolumeAccuracySettings& s)
{
  vtkNew<vtkPostFXVolumeReferenceAO> ao;
  ao->SetInputData(image);
  ao->SetVolumeProperty(volume->GetProperty());
  ao->SetCamera(camera);
  ao->SetImageSize(s.Width, s.Height);
  ao->SetRadius(radius);
  ao->SetRaysPerPixel(s.Rays);
  ao->SetOpacityThreshold(threshold);
  ao->SetSampleDistance(step);
  ao->SetEstimator(estimator);
  const auto start = std::chrono::steady_clock::now();
  ao->Update();
  Reference r;
  r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.IsoValue = ao->GetIsoValue();
  vtkImageData* output = ao->GetOutput();
  vtkNew<vtkFloatArray> occlusion;
  occlusion->DeepCopy(output->GetPointData()->GetArray("Occlusion"));
  vtkNew<vtkUnsignedCharArray> covered;
  covered->DeepCopy(output->GetPointData()->GetArray("Covered"));
  for (vtkIdType i = 0; i < covered->GetNumberOfTuples(); ++i)
  {
    r.Covered += covered->GetValue(i) ? 1 : 0;
  }
  r.Occlusion = ScalarImage(s.Width, s.Height, occlusion);
  r.Mask = ScalarImage(s.Width, s.Height, covered);
  return r;
}

double RMSE(vtkImageData* occlusion, const Reference& reference)
{
  if (reference.Covered == 0)
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  vtkNew<vtkPostFXImageError> error;
  error->SetInputData(occlusion);
  error->SetReferenceData(reference.Occlusion);
  error->SetMaskData(reference.Mask);
  error->Update();
  return error->GetRMSE();
}

// A configuration: no AO (the volume alone), or one method at one quality.
struct Configuration
{
  std::string Method;
  std::string Quality;
  vtkSmartPointer<vtkRenderPass> Pass;
  vtkSmartPointer<vtkPostFXSSAOPass> AO; // null for the volume alone
  std::vector<double> RunMedians;        // frame ms
  std::vector<double> AORunMedians;      // the AO's stages after the capture, ms
  std::vector<double> CaptureRunMedians; // the capture (the ray cast and any volume occlusion), ms
  double RMSESurface = 0.0, RMSEIsosurface = 0.0;
  vtkIdType Captured = 0; // pixels covered by the surface reference where the capture has a depth
  vtkSmartPointer<vtkFloatArray> Occlusion;
};

// Writes the surface reference, the isosurface reference and `best` side by side (white = open).
void WriteMontage(const std::string& path, const Reference& surface, const Reference& iso,
  vtkFloatArray* best, int width, int height)
{
  std::vector<float> montage(static_cast<size_t>(3) * width * height, 0.0f);
  vtkDataArray* panels[3] = { surface.Occlusion->GetPointData()->GetScalars(),
    iso.Occlusion->GetPointData()->GetScalars(), best };
  for (int p = 0; p < 3; ++p)
  {
    for (int y = 0; y < height; ++y)
    {
      for (int x = 0; x < width; ++x)
      {
        montage[(static_cast<size_t>(y) * 3 + p) * width + x] =
          static_cast<float>(panels[p]->GetComponent(static_cast<vtkIdType>(y) * width + x, 0));
      }
    }
  }
  std::string problem;
  if (!PostFXDemo::WriteGrayImage(montage.data(), 3 * width, height, true, path, problem))
  {
    std::cerr << "postfx-volume-bench: " << problem << "\n";
  }
}
}

int PostFXBench::RunVolumeAccuracy(const VolumeAccuracySettings& s)
{
  std::ofstream csv(s.Output + "/volume-accuracy.csv");
  csv << "scene,method,quality,rmse_surface,rmse_isosurface,ms,ao_ms,capture_ms,traced_ms\n";
  std::ofstream references(s.Output + "/volume-references.csv");
  references << "scene,width,height,rays,radius,opacity_threshold,sample_distance,isovalue,"
                "surface_s,isosurface_s,surface_covered,isosurface_covered,captured_covered\n";
  std::vector<PostFXBench::Series> series;
  for (const VolumeCase& scene : Cases)
  {
    if (!s.Only.empty() && s.Only != scene.Name)
    {
      continue;
    }
    std::string problem;
    vtkSmartPointer<vtkImageData> image =
      scene.Path ? PostFXDemo::ReadVolume(s.Data + "/" + scene.Path, problem) : ProceduralVolume();
    vtkSmartPointer<vtkVolume> volume = image
      ? PostFXDemo::MakeVolume(image, scene.Preset, vtkVolumeMapper::COMPOSITE_BLEND, problem)
      : nullptr;
    if (!volume)
    {
      std::cerr << "postfx-volume-bench: " << scene.Name << ": " << problem << "\n";
      return 1;
    }
    // One sample distance for the ray caster and the references: half the
    // smallest spacing, fixed (the mapper must not trade samples for time).
    double spacing[3];
    image->GetSpacing(spacing);
    const double step = 0.5 * std::min({ spacing[0], spacing[1], spacing[2] });
    if (auto* smart = vtkSmartVolumeMapper::SafeDownCast(volume->GetMapper()))
    {
      smart->AutoAdjustSampleDistancesOff();
      smart->SetSampleDistance(step);
    }
    vtkNew<vtkRenderer> renderer;
    const double radius = PostFXDemo::BuildVolumeScene(renderer, volume, nullptr, 2, scene.UpSign);
    vtkNew<vtkRenderWindow> window;
    window->SetMultiSamples(0);
    window->SetOffScreenRendering(1);
    window->SetSize(s.Width, s.Height);
    window->AddRenderer(renderer);
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<PostFXTimedPass> timed;
    renderer->SetPass(timed);
    timed->SetDelegatePass(steps);
    window->Render();

    std::vector<Configuration> configurations;
    configurations.push_back({ "none", "-", vtkSmartPointer<vtkRenderPass>(steps.Get()), nullptr });
    for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
    {
      // Crytek and DepthOnly have one sample pattern: quality "-".
      const bool graded = vtkPostFXSSAOPass::GetMethodUsesQuality(method);
      for (int quality = graded ? vtkPostFXSSAOPass::Low : vtkPostFXSSAOPass::High;
        quality <= (graded ? vtkPostFXSSAOPass::Ultra : vtkPostFXSSAOPass::High); ++quality)
      {
        vtkNew<vtkPostFXSSAOPass> ao;
        ao->SetDelegatePass(steps);
        ao->SetMethod(method);
        ao->SetQuality(quality);
        ao->SetRadius(radius);
        ao->ReuseUnchangedOcclusionOff(); // every timed frame computes the occlusion
        if (s.Threshold > 0.0)
        {
          ao->SetVolumeOpacityThreshold(s.Threshold);
        }
        configurations.push_back(
          { vtkPostFXSSAOPass::GetMethodName(method), graded ? QualityNames[quality] : "-",
            vtkSmartPointer<vtkRenderPass>(ao.Get()), ao.Get() });
      }
    }
    // The volume occlusion (rays x steps) over the methods that read the
    // volume's normals, at the qualities that did best on volumes.
    const struct
    {
      int Method, Quality, Rays, Steps;
    } traced[] = { { vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::Low, 4, 8 },
      { vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::Low, 8, 8 },
      { vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::Low, 16, 8 },
      { vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::Low, 8, 16 },
      { vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::High, 8, 8 },
      { vtkPostFXSSAOPass::Hemisphere, vtkPostFXSSAOPass::High, 8, 8 } };
    for (const auto& t : traced)
    {
      vtkNew<vtkPostFXSSAOPass> ao;
      ao->SetDelegatePass(steps);
      ao->SetMethod(t.Method);
      ao->SetQuality(t.Quality);
      ao->SetRadius(radius);
      ao->SetVolumeOcclusionRays(t.Rays);
      ao->SetVolumeOcclusionSteps(t.Steps);
      ao->ReuseUnchangedOcclusionOff();
      if (s.Threshold > 0.0)
      {
        ao->SetVolumeOpacityThreshold(s.Threshold);
      }
      configurations.push_back({ vtkPostFXSSAOPass::GetMethodName(t.Method),
        std::string(QualityNames[t.Quality]) + "+VO" + std::to_string(t.Rays) + "x" +
          std::to_string(t.Steps),
        vtkSmartPointer<vtkRenderPass>(ao.Get()), ao.Get() });
    }
    const double threshold = configurations[1].AO->GetVolumeOpacityThreshold();

    std::cout << scene.Name << ": tracing the references (" << s.Width << "x" << s.Height << ", "
              << s.Rays << " rays)\n";
    vtkCamera* camera = renderer->GetActiveCamera();
    const Reference surface = TraceReference(
      image, volume, camera, radius, threshold, step, vtkPostFXVolumeReferenceAO::Surface, s);
    const Reference iso = TraceReference(image, volume, camera, radius, threshold, step,
      vtkPostFXVolumeReferenceAO::BinaryIsosurface, s);
    std::printf("  surface %.1f s (%lld px), isosurface %.1f s (%lld px, isovalue %g)\n",
      surface.Seconds, static_cast<long long>(surface.Covered), iso.Seconds,
      static_cast<long long>(iso.Covered), iso.IsoValue);

    // Accuracy: one frame of each configuration at the references' camera.
    vtkDataArray* surfaceCovered = surface.Mask->GetPointData()->GetScalars();
    for (Configuration& c : configurations)
    {
      timed->SetDelegatePass(c.Pass);
      window->Render();
      vtkNew<vtkImageData> occlusion;
      if (c.AO && c.AO->ReadOcclusion(occlusion))
      {
        c.Occlusion = vtkFloatArray::SafeDownCast(occlusion->GetPointData()->GetScalars());
      }
      else
      {
        c.Occlusion = vtkSmartPointer<vtkFloatArray>::New();
        c.Occlusion->SetNumberOfTuples(static_cast<vtkIdType>(s.Width) * s.Height);
        c.Occlusion->FillValue(0.0f);
        occlusion->SetDimensions(s.Width, s.Height, 1);
        occlusion->GetPointData()->SetScalars(c.Occlusion);
      }
      vtkNew<vtkImageData> depth;
      if (c.AO && c.AO->GetGBuffer()->ReadViewDepth(depth))
      {
        vtkDataArray* viewDepth = depth->GetPointData()->GetArray("ViewDepth");
        for (vtkIdType i = 0; viewDepth && i < viewDepth->GetNumberOfTuples(); ++i)
        {
          c.Captured += surfaceCovered->GetComponent(i, 0) > 0 && viewDepth->GetComponent(i, 0) > 0;
        }
      }
      c.RMSESurface = RMSE(occlusion, surface);
      c.RMSEIsosurface = RMSE(occlusion, iso);
    }
    const Configuration* best = &configurations[1];
    for (const Configuration& c : configurations)
    {
      if (c.AO && c.RMSESurface < best->RMSESurface)
      {
        best = &c;
      }
    }

    // Time: frames interleaved over the configurations, median per run; the
    // stage timer's fences give the AO's own share (its stages but the capture).
    vtkPostFXStageTimer::SetTimingEnabled(true);
    for (int run = 0; run < s.Runs; ++run)
    {
      std::vector<std::vector<double>> ms(configurations.size()), aoMs(configurations.size()),
        captureMs(configurations.size());
      for (int frame = 0; frame < WarmUpFrames + s.Frames; ++frame)
      {
        for (size_t i = 0; i < configurations.size(); ++i)
        {
          timed->SetDelegatePass(configurations[i].Pass);
          vtkPostFXStageTimer::Reset();
          window->Render();
          double ao = 0.0, capture = 0.0;
          for (const vtkPostFXStageTimer::Stage& stage : vtkPostFXStageTimer::GetStages())
          {
            const bool aoStage = stage.Name.rfind("ao.", 0) == 0;
            ao += aoStage && stage.Name != "ao.capture" ? stage.Milliseconds : 0.0;
            capture += stage.Name == "ao.capture" ? stage.Milliseconds : 0.0;
          }
          if (frame >= WarmUpFrames)
          {
            ms[i].push_back(timed->GetLastCPUMilliseconds());
            aoMs[i].push_back(ao);
            captureMs[i].push_back(capture);
          }
        }
      }
      for (size_t i = 0; i < configurations.size(); ++i)
      {
        configurations[i].RunMedians.push_back(PostFXBench::Median(ms[i]));
        configurations[i].AORunMedians.push_back(PostFXBench::Median(aoMs[i]));
        configurations[i].CaptureRunMedians.push_back(PostFXBench::Median(captureMs[i]));
      }
    }
    vtkPostFXStageTimer::SetTimingEnabled(false);

    // The volume occlusion is traced in the capture: its time is the capture's
    // beyond that of the configurations without it (their median).
    std::vector<double> plainCaptures;
    for (const Configuration& c : configurations)
    {
      if (c.AO && c.AO->GetVolumeOcclusionRays() == 0)
      {
        plainCaptures.push_back(PostFXBench::Median(c.CaptureRunMedians));
      }
    }
    const double plainCapture = PostFXBench::Median(plainCaptures);
    PostFXBench::Series points{ scene.Name, {}, {}, false, false };
    for (const Configuration& c : configurations)
    {
      const double ms = PostFXBench::Median(c.RunMedians),
                   aoMs = PostFXBench::Median(c.AORunMedians),
                   captureMs = PostFXBench::Median(c.CaptureRunMedians);
      const double tracedMs =
        c.AO && c.AO->GetVolumeOcclusionRays() > 0 ? std::max(captureMs - plainCapture, 0.0) : 0.0;
      csv << scene.Name << "," << c.Method << "," << c.Quality << "," << c.RMSESurface << ","
          << c.RMSEIsosurface << "," << ms << "," << aoMs << "," << captureMs << "," << tracedMs
          << "\n";
      std::printf("  %-10s %-11s rmse surface %.4f  isosurface %.4f  frame %8.2f ms  AO %7.2f ms"
                  "  traced %7.2f ms\n",
        c.Method.c_str(), c.Quality.c_str(), c.RMSESurface, c.RMSEIsosurface, ms, aoMs, tracedMs);
      if (c.AO)
      {
        points.X.push_back(aoMs + tracedMs);
        points.Y.push_back(c.RMSESurface);
      }
    }
    series.push_back(points);
    references << scene.Name << "," << s.Width << "," << s.Height << "," << s.Rays << "," << radius
               << "," << threshold << "," << step << "," << iso.IsoValue << "," << surface.Seconds
               << "," << iso.Seconds << "," << surface.Covered << "," << iso.Covered << ","
               << best->Captured << "\n";
    WriteMontage(s.Output + "/volume-ao-" + scene.Name + ".png", surface, iso, best->Occlusion,
      s.Width, s.Height);

    renderer->SetPass(nullptr);
    timed->SetDelegatePass(nullptr);
    for (Configuration& c : configurations)
    {
      c.Pass->ReleaseGraphicsResources(window);
    }
    timed->ReleaseGraphicsResources(window);
  }

  PostFXBench::ChartSpec spec;
  spec.Title = "Volume AO, " + std::to_string(s.Width) + "x" + std::to_string(s.Height) +
    ": RMSE against the surface reference vs AO time (each point a method and quality)";
  spec.XLabel = "AO ms (its stages after the capture, and any volume occlusion traced in it)";
  spec.YLabel = "RMSE vs vtkPostFXVolumeReferenceAO (Surface)";
  std::string problem;
  if (!PostFXBench::WriteChart(s.Output + "/volume-accuracy.png", spec, series, problem))
  {
    std::cerr << "postfx-volume-bench: " << problem << "\n";
    return 1;
  }
  std::cout << "wrote " << s.Output << "/volume-accuracy.csv, volume-references.csv, "
            << "volume-accuracy.png and volume-ao-<scene>.png\n";
  return 0;
}
