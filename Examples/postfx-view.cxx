// postfx-view: render the default PostFX scene, a mesh, a volume, or a volume
// with meshes inside it, with SSAO, bloom and FXAA (vtkPostFXPass). The flags
// are in Usage() below, printed by `postfx-view --help`. With --output it
// renders once offscreen and writes the image; otherwise it opens a window.
#include "PostFXDemoScene.h"
#include "PostFXImageWriter.h"
#include "PostFXMeshReader.h"
#include "PostFXVolumeReader.h"
#include "PostFXVolumeScene.h"

#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkImageData.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr int NoAO = -1; // Options::AO: off

struct Options
{
  int AO = vtkPostFXSSAOPass::Crytek; // a vtkPostFXSSAOPass method, or NoAO
  bool Bloom = true;
  bool SeedBloom = false; // --bloom seed: the report's kernel instead of the mip chain
  bool AOOnly = false;
  bool FXAA = true; // the PostFX targets are single-sampled: without it silhouettes are jagged
  int Temporal = -1; // temporal AO: 1 on, 0 off, < 0: on in the window, off offscreen
  int Width = 1024;
  int Height = 768;
  double Radius = -1.0; // < 0: the scene's suggestion
  int Up = -1;          // up axis: 0 = x, 1 = y, 2 = z; < 0: y for meshes, z for volumes
  int UpSign = 1;       // --up -z: the axis points down
  int Quality = vtkPostFXSSAOPass::High;
  std::string Output;
  std::vector<std::string> Inputs; // meshes and at most one volume
  std::string TransferFunction = "ramp";
  int BlendMode = vtkVolumeMapper::COMPOSITE_BLEND;
  double IsoValue = 0.0;
  bool Iso = false;
  double VolumeThreshold = 0.5;
  double VolumeOcclusionRays = 0.0; // a whole number, checked when parsed
  double BloomThreshold = -1.0; // < 0: the pass's default
};

// A finite number in [low, high]; `problem` names the flag and what it wants.
bool ParseNumber(const std::string& flag, const std::string& text, double low, double high,
  const char* wanted, double& out, std::string& problem)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(value) || value < low || value > high)
  {
    problem = "bad " + flag + " '" + text + "' (" + wanted + ")";
    return false;
  }
  out = value;
  return true;
}

// One of `names` (their index in `out`); `problem` lists them.
template <size_t N>
bool ParseChoice(const std::string& flag, const std::string& text, const char* const (&names)[N],
  int& out, std::string& problem)
{
  const auto found = std::find(std::begin(names), std::end(names), text);
  if (found == std::end(names))
  {
    problem = "bad " + flag + " '" + text + "' (" + names[0];
    for (size_t i = 1; i < N; ++i)
    {
      problem += (i + 1 < N ? ", " : " or ") + std::string(names[i]);
    }
    problem += ")";
    return false;
  }
  out = static_cast<int>(found - std::begin(names));
  return true;
}

// The --ao choices, from the method table: "crytek|depth|...|off".
std::string AOChoices(const char* separator, const char* last)
{
  std::string choices = vtkPostFXSSAOPass::GetMethodCommandLineName(0);
  for (int method = 1; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
  {
    choices = choices + separator + vtkPostFXSSAOPass::GetMethodCommandLineName(method);
  }
  return choices + last + "off";
}

// The usage text, written once: --help prints it (README.md and
// docs/user-guide.md quote it), a bad command line prints it after the problem.
void PrintUsage(std::ostream& out)
{
  out << "usage: postfx-view [--ao " << AOChoices("|", "|") << "] [--bloom mipchain|seed|off]\n"
      << "                   [--size WxH] [--output FILE.png|FILE.exr]\n"
      << "                   [--input MESH.{ply,vtp,stl,obj,vtk} | "
         "VOLUME.{vti,mhd,mha,nrrd,nhdr,vtk} | headsq/quarter.1]...\n"
      << "                   [--radius WORLD_UNITS] [--quality low|medium|high|ultra]\n"
      << "                   [--up [-]x|y|z] [--ao-only] [--fxaa | --no-fxaa]\n"
      << "                   [--temporal | --no-temporal]\n"
      << "                   [--tf " << PostFXDemo::TransferFunctionPresets() << "]\n"
      << "                   [--blend composite|mip|minip|average] [--iso VALUE]\n"
      << "                   [--volume-threshold 0.01..0.99] [--volume-occlusion RAYS]\n"
      << "                   [--bloom-threshold T]\n"
      << "Renders the procedural default scene, or the meshes and volume given with --input\n"
      << "(AO: a vtkPostFXSSAOPass method's command-line or class name, any case). FXAA is on\n"
      << "unless --no-fxaa; temporal AO is on in the window unless --no-temporal. With\n"
      << "--output it renders once offscreen and writes the image; otherwise a window opens:\n"
      << "a = cycle AO, b = cycle bloom, o = AO-only view, t = temporal AO, q = quit.\n";
}

// The flags that take a number in a range, and where it goes.
struct NumberFlag
{
  const char* Name;
  double Low;
  double High;
  const char* Wanted;
  double Options::* Value;
};
const NumberFlag NumberFlags[] = {
  { "--iso", -HUGE_VAL, HUGE_VAL, "a scalar value of the volume", &Options::IsoValue },
  { "--volume-threshold", 0.01, 0.99, "an opacity in [0.01, 0.99]", &Options::VolumeThreshold },
  { "--volume-occlusion", 0.0, 64.0, "a whole number of rays in [0, 64]",
    &Options::VolumeOcclusionRays },
  { "--bloom-threshold", 0.0, 1e6, "a brightness >= 0", &Options::BloomThreshold },
  { "--radius", std::numeric_limits<double>::min(), HUGE_VAL, "a positive length in world units",
    &Options::Radius },
};

int Usage(const std::string& problem)
{
  std::cerr << "postfx-view: " << problem << "\n";
  PrintUsage(std::cerr);
  return 2;
}

bool ParseOptions(int argc, char* argv[], Options& options, std::string& problem)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string flag = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc)
      {
        problem = flag + " needs a value";
        return false;
      }
      out = argv[++i];
      return true;
    };
    std::string v;
    auto number = [&](double low, double high, const char* wanted, double& out) {
      return value(v) && ParseNumber(flag, v, low, high, wanted, out, problem);
    };
    auto choice = [&](const auto& names, int& out) {
      return value(v) && ParseChoice(flag, v, names, out, problem);
    };
    const NumberFlag* numeric = std::find_if(std::begin(NumberFlags), std::end(NumberFlags),
      [&flag](const NumberFlag& f) { return flag == f.Name; });
    if (numeric != std::end(NumberFlags))
    {
      if (!number(numeric->Low, numeric->High, numeric->Wanted, options.*(numeric->Value)))
        return false;
      if (flag == "--volume-occlusion" &&
        options.VolumeOcclusionRays != std::floor(options.VolumeOcclusionRays))
      {
        problem = "bad --volume-occlusion '" + v + "' (" + numeric->Wanted + ")";
        return false;
      }
      options.Iso = options.Iso || flag == "--iso";
    }
    else if (flag == "--ao")
    {
      if (!value(v))
        return false;
      options.AO = v == "off" ? NoAO : vtkPostFXSSAOPass::GetMethodFromName(v.c_str());
      if (v != "off" && options.AO < 0)
      {
        problem = "unknown --ao '" + v + "' (" + AOChoices(", ", " or ") + ")";
        return false;
      }
    }
    else if (flag == "--bloom")
    {
      if (!value(v))
        return false;
      if (v != "mipchain" && v != "seed" && v != "off")
      {
        problem = "unknown --bloom '" + v + "' (mipchain, seed or off)";
        return false;
      }
      options.Bloom = v != "off";
      options.SeedBloom = v == "seed";
    }
    else if (flag == "--size")
    {
      if (!value(v))
        return false;
      int w = 0, h = 0;
      char x = 0;
      std::istringstream in(v);
      if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || w < 1 || h < 1 || w > 16384 ||
        h > 16384 || !in.eof())
      {
        problem = "bad --size '" + v + "' (e.g. 1024x768)";
        return false;
      }
      options.Width = w;
      options.Height = h;
    }
    else if (flag == "--output")
    {
      if (!value(options.Output))
        return false;
    }
    else if (flag == "--input")
    {
      if (!value(v))
        return false;
      options.Inputs.push_back(v);
    }
    else if (flag == "--tf")
    {
      if (!value(options.TransferFunction))
        return false;
    }
    else if (flag == "--blend")
    {
      // vtkVolumeMapper's order: COMPOSITE, MAXIMUM_INTENSITY, MINIMUM_INTENSITY,
      // AVERAGE_INTENSITY.
      static const char* const names[] = { "composite", "mip", "minip", "average" };
      if (!choice(names, options.BlendMode))
        return false;
    }
    else if (flag == "--quality")
    {
      static const char* const names[] = { "low", "medium", "high", "ultra" };
      if (!choice(names, options.Quality))
        return false;
    }
    else if (flag == "--up")
    {
      if (!value(v))
        return false;
      const bool down = !v.empty() && v[0] == '-';
      const std::string axis = down ? v.substr(1) : v;
      if (axis != "x" && axis != "y" && axis != "z")
      {
        problem = "bad --up '" + v + "' (x, y, z, -x, -y or -z)";
        return false;
      }
      options.Up = axis[0] - 'x';
      options.UpSign = down ? -1 : 1;
    }
    else if (flag == "--ao-only")
    {
      options.AOOnly = true;
    }
    else if (flag == "--fxaa" || flag == "--no-fxaa")
    {
      options.FXAA = flag == "--fxaa";
    }
    else if (flag == "--temporal" || flag == "--no-temporal")
    {
      options.Temporal = flag == "--temporal" ? 1 : 0;
    }
    else if (flag == "--help" || flag == "-h")
    {
      problem = "help";
      return false;
    }
    else
    {
      problem = "unknown flag '" + flag + "'";
      return false;
    }
  }
  return true;
}

// The scene from the inputs: the default scene, a mesh on a floor, or a volume
// (with the meshes and --iso surface inside it). Returns the AO radius it suits.
bool BuildScene(vtkRenderer* renderer, const Options& o, double& radius, std::string& problem)
{
  if (o.Inputs.empty())
  {
    if (o.Iso)
    {
      problem = "--iso needs a volume --input";
      return false;
    }
    radius = PostFXDemo::BuildDefaultScene(renderer);
    return true;
  }
  vtkSmartPointer<vtkImageData> image;
  vtkNew<vtkAppendPolyData> meshes;
  int meshCount = 0;
  for (const std::string& input : o.Inputs)
  {
    if (PostFXDemo::IsVolumePath(input))
    {
      if (image)
      {
        problem = "one volume at a time ('" + input + "' is the second)";
        return false;
      }
      image = PostFXDemo::ReadVolume(input, problem);
      if (!image)
      {
        return false;
      }
    }
    else
    {
      vtkSmartPointer<vtkPolyData> mesh = PostFXDemo::ReadMesh(input, problem);
      if (!mesh)
      {
        return false;
      }
      meshes->AddInputData(mesh);
      ++meshCount;
    }
  }
  if (!image)
  {
    if (o.Iso)
    {
      problem = "--iso needs a volume --input";
      return false;
    }
    meshes->Update();
    radius = PostFXDemo::BuildMeshScene(renderer, meshes->GetOutput(), o.Up < 0 ? 1 : o.Up);
    return true;
  }
  if (o.Iso)
  {
    meshes->AddInputData(PostFXDemo::Isosurface(image, o.IsoValue));
    ++meshCount;
  }
  vtkSmartPointer<vtkVolume> volume =
    PostFXDemo::MakeVolume(image, o.TransferFunction, o.BlendMode, problem);
  if (!volume)
  {
    return false;
  }
  vtkSmartPointer<vtkPolyData> inside;
  if (meshCount > 0)
  {
    meshes->Update();
    inside = meshes->GetOutput();
  }
  radius = PostFXDemo::BuildVolumeScene(renderer, volume, inside, o.Up < 0 ? 2 : o.Up, o.UpSign);
  return true;
}

// The pass chain from the options: vtkPostFXPass's switches and its passes' settings.
void ApplyOptions(vtkPostFXPass* postfx, const Options& o)
{
  vtkPostFXSSAOPass* ao = postfx->GetSSAOPass();
  postfx->SetAmbientOcclusion(o.AO != NoAO);
  if (o.AO != NoAO)
  {
    ao->SetMethod(o.AO);
  }
  ao->SetQuality(o.Quality);
  ao->SetTemporal(o.Temporal > 0);
  ao->SetOutputMode(o.AOOnly ? vtkPostFXSSAOPass::OcclusionOnly : vtkPostFXSSAOPass::Composite);
  postfx->SetBloom(o.Bloom && !o.AOOnly);
  postfx->GetBloomPass()->SetMethod(
    o.SeedBloom ? vtkPostFXBloomPass::Seed : vtkPostFXBloomPass::MipChain);
  postfx->SetAntiAliasing(o.FXAA);
}

struct Viewer
{
  Options Settings;
  vtkNew<vtkPostFXPass> PostFX;
};

void OnKey(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* viewer = static_cast<Viewer*>(clientData);
  auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
  const std::string key = interactor->GetKeySym() ? interactor->GetKeySym() : "";
  Options& o = viewer->Settings;
  if (key == "a")
  {
    // Every method in table order, then off, then the first method again.
    o.AO = o.AO + 1 < vtkPostFXSSAOPass::GetNumberOfMethods() ? o.AO + 1 : NoAO;
  }
  else if (key == "b")
  {
    // off -> mip chain -> seed -> off
    if (!o.Bloom)
    {
      o.Bloom = true;
      o.SeedBloom = false;
    }
    else if (!o.SeedBloom)
    {
      o.SeedBloom = true;
    }
    else
    {
      o.Bloom = false;
    }
  }
  else if (key == "o")
  {
    o.AOOnly = !o.AOOnly;
  }
  else if (key == "t")
  {
    o.Temporal = o.Temporal > 0 ? 0 : 1;
  }
  else
  {
    return;
  }
  std::cout << "AO: " << (o.AO == NoAO ? "off" : vtkPostFXSSAOPass::GetMethodCommandLineName(o.AO))
            << ", bloom: "
            << (!o.Bloom         ? "off"
                   : o.SeedBloom ? "seed"
                                 : "mipchain")
            << ", view: " << (o.AOOnly ? "AO only" : "composite")
            << ", temporal AO: " << (o.Temporal > 0 ? "on" : "off") << std::endl;
  ApplyOptions(viewer->PostFX, o);
  interactor->Render();
}
}

int main(int argc, char* argv[])
{
  Viewer viewer;
  std::string problem;
  if (!ParseOptions(argc, argv, viewer.Settings, problem))
  {
    if (problem == "help")
    {
      PrintUsage(std::cout);
      return 0;
    }
    return Usage(problem);
  }
  Options& o = viewer.Settings;
  const bool offscreen = !o.Output.empty();
  if (o.Temporal < 0)
  {
    o.Temporal = offscreen ? 0 : 1; // one offscreen frame has no history to use
  }
  if (!offscreen && !std::getenv("DISPLAY"))
  {
    return Usage("no display: pass --output FILE.png to render offscreen (or run under xvfb-run)");
  }

  vtkNew<vtkRenderer> renderer;
  double radius = 0.0;
  if (!BuildScene(renderer, o, radius, problem))
  {
    std::cerr << "postfx-view: " << problem << "\n";
    return 1;
  }
  viewer.PostFX->GetSSAOPass()->SetRadius(o.Radius > 0.0 ? o.Radius : radius);
  viewer.PostFX->GetSSAOPass()->SetVolumeOpacityThreshold(o.VolumeThreshold);
  viewer.PostFX->GetSSAOPass()->SetVolumeOcclusionRays(static_cast<int>(o.VolumeOcclusionRays));
  if (o.BloomThreshold >= 0.0)
  {
    viewer.PostFX->GetBloomPass()->SetThreshold(o.BloomThreshold);
  }
  ApplyOptions(viewer.PostFX, o);
  renderer->SetPass(viewer.PostFX);

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0); // the passes render into single-sample targets
  window->SetSize(o.Width, o.Height);
  window->AddRenderer(renderer);
  window->SetWindowName("postfx-view");

  if (offscreen)
  {
    window->SetOffScreenRendering(1);
    window->Render();
    if (!PostFXDemo::WriteWindowImage(window, o.Output, problem))
    {
      std::cerr << "postfx-view: " << problem << "\n";
      return 1;
    }
    std::cout << "wrote " << o.Output << " (" << o.Width << "x" << o.Height << ")\n";
    return 0;
  }

  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(window);
  vtkNew<vtkCallbackCommand> keys;
  keys->SetCallback(OnKey);
  keys->SetClientData(&viewer);
  interactor->AddObserver(vtkCommand::KeyPressEvent, keys);
  std::cout << "keys: a = cycle AO (" << AOChoices("/", "/")
            << "), b = cycle bloom (mipchain/seed/off), o = AO-only view, t = temporal AO, q = quit\n";
  window->Render();
  interactor->Start();
  return 0;
}
