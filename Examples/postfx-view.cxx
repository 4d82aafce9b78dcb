// postfx-view: render the default PostFX scene, or a mesh, with SSAO and bloom.
//
//   postfx-view [--ao crytek|depth|hemisphere|horizon|off] [--bloom mipchain|seed|off] [--size WxH]
//               [--output FILE.png|FILE.exr] [--input MESH] [--radius R]
//               [--up x|y|z] [--ao-only] [--fxaa]
//
// With --output it renders once offscreen and writes the image; otherwise it
// opens a window (keys: a = cycle AO method, b = cycle bloom, o = toggle the
// AO-only view, q = quit).
#include "PostFXDemoScene.h"
#include "PostFXImageWriter.h"

#include "vtkCallbackCommand.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOpenGLFXAAPass.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
enum class AOChoice
{
  Crytek,
  Depth,
  Hemisphere,
  Horizon,
  Off
};

struct Options
{
  AOChoice AO = AOChoice::Crytek;
  bool Bloom = true;
  bool SeedBloom = false; // --bloom seed: the report's kernel instead of the mip chain
  bool AOOnly = false;
  bool FXAA = false;
  int Width = 1024;
  int Height = 768;
  double Radius = -1.0; // < 0: the scene's suggestion
  int Up = 1;           // the mesh's up axis: 0 = x, 1 = y, 2 = z
  int Quality = vtkPostFXSSAOPass::High;
  std::string Output;
  std::string Input;
};

int Usage(const std::string& problem)
{
  std::cerr << "postfx-view: " << problem << "\n"
            << "usage: postfx-view [--ao crytek|depth|hemisphere|horizon|off] [--bloom mipchain|seed|off] [--size WxH]\n"
            << "                   [--output FILE.png|FILE.exr] [--input MESH.{ply,vtp,stl,obj,vtk}]\n"
            << "                   [--radius WORLD_UNITS] [--quality low|medium|high|ultra]\n"
            << "                   [--up x|y|z] [--ao-only] [--fxaa]\n";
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
    if (flag == "--ao")
    {
      if (!value(v))
        return false;
      if (v == "crytek")
        options.AO = AOChoice::Crytek;
      else if (v == "depth")
        options.AO = AOChoice::Depth;
      else if (v == "hemisphere")
        options.AO = AOChoice::Hemisphere;
      else if (v == "horizon")
        options.AO = AOChoice::Horizon;
      else if (v == "off")
        options.AO = AOChoice::Off;
      else
      {
        problem = "unknown --ao '" + v + "' (crytek, depth, hemisphere, horizon or off)";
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
      if (!value(options.Input))
        return false;
    }
    else if (flag == "--radius")
    {
      if (!value(v))
        return false;
      char* end = nullptr;
      options.Radius = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(options.Radius > 0.0))
      {
        problem = "bad --radius '" + v + "' (a positive length in world units)";
        return false;
      }
    }
    else if (flag == "--quality")
    {
      if (!value(v))
        return false;
      const char* names[] = { "low", "medium", "high", "ultra" };
      const auto found = std::find(std::begin(names), std::end(names), v);
      if (found == std::end(names))
      {
        problem = "bad --quality '" + v + "' (low, medium, high or ultra)";
        return false;
      }
      options.Quality = static_cast<int>(found - std::begin(names));
    }
    else if (flag == "--up")
    {
      if (!value(v))
        return false;
      if (v != "x" && v != "y" && v != "z")
      {
        problem = "bad --up '" + v + "' (x, y or z)";
        return false;
      }
      options.Up = v[0] - 'x';
    }
    else if (flag == "--ao-only")
    {
      options.AOOnly = true;
    }
    else if (flag == "--fxaa")
    {
      options.FXAA = true;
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

std::string Extension(const std::string& path)
{
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path, std::string& problem)
{
  if (!std::ifstream(path).good())
  {
    problem = "cannot open '" + path + "'";
    return nullptr;
  }
  const std::string ext = Extension(path);
  vtkSmartPointer<vtkPolyData> mesh;
  if (ext == "ply")
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    mesh = reader->GetOutput();
  }
  else if (ext == "vtp")
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    mesh = reader->GetOutput();
  }
  else if (ext == "stl")
  {
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    mesh = reader->GetOutput();
  }
  else if (ext == "obj")
  {
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    mesh = reader->GetOutput();
  }
  else if (ext == "vtk")
  {
    vtkNew<vtkGenericDataObjectReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    if (vtkDataSet* data = vtkDataSet::SafeDownCast(reader->GetOutput()))
    {
      vtkNew<vtkDataSetSurfaceFilter> surface;
      surface->SetInputData(data);
      surface->Update();
      mesh = surface->GetOutput();
    }
  }
  else
  {
    problem = "unsupported file type '." + ext + "' (ply, vtp, stl, obj or vtk)";
    return nullptr;
  }
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    problem = "'" + path + "' holds no surface to show";
    return nullptr;
  }
  return mesh;
}

// The pass chain, built in one place: [FXAA] <- [bloom] <- [SSAO] <- render steps.
struct Chain
{
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkPostFXSSAOPass> AO;
  vtkNew<vtkPostFXBloomPass> Bloom;
  vtkNew<vtkOpenGLFXAAPass> FXAA;

  void Apply(vtkRenderer* renderer, const Options& o)
  {
    vtkRenderPass* top = this->Steps;
    if (o.AO != AOChoice::Off)
    {
      static const int methods[] = { vtkPostFXSSAOPass::Crytek, vtkPostFXSSAOPass::DepthOnly,
        vtkPostFXSSAOPass::Hemisphere, vtkPostFXSSAOPass::Horizon };
      this->AO->SetMethod(methods[static_cast<int>(o.AO)]);
      this->AO->SetQuality(o.Quality);
      this->AO->SetOutputMode(o.AOOnly ? vtkPostFXSSAOPass::OcclusionOnly
                                       : vtkPostFXSSAOPass::Composite);
      this->AO->SetDelegatePass(top);
      top = this->AO;
    }
    if (o.Bloom && !o.AOOnly)
    {
      this->Bloom->SetMethod(o.SeedBloom ? vtkPostFXBloomPass::Seed : vtkPostFXBloomPass::MipChain);
      this->Bloom->SetDelegatePass(top);
      top = this->Bloom;
    }
    if (o.FXAA)
    {
      this->FXAA->SetDelegatePass(top);
      top = this->FXAA;
    }
    renderer->SetPass(top);
  }
};

struct Viewer
{
  Options Settings;
  Chain Passes;
  vtkRenderer* Renderer = nullptr;
};

void OnKey(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* viewer = static_cast<Viewer*>(clientData);
  auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
  const std::string key = interactor->GetKeySym() ? interactor->GetKeySym() : "";
  Options& o = viewer->Settings;
  if (key == "a")
  {
    o.AO = static_cast<AOChoice>((static_cast<int>(o.AO) + 1) % 5);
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
  else
  {
    return;
  }
  static const char* const aoNames[] = { "crytek", "depth", "hemisphere", "horizon", "off" };
  std::cout << "AO: " << aoNames[static_cast<int>(o.AO)]
            << ", bloom: " << (!o.Bloom ? "off" : o.SeedBloom ? "seed" : "mipchain") << ", view: " << (o.AOOnly ? "AO only" : "composite")
            << std::endl;
  viewer->Passes.Apply(viewer->Renderer, o);
  interactor->Render();
}
}

int main(int argc, char* argv[])
{
  Viewer viewer;
  std::string problem;
  if (!ParseOptions(argc, argv, viewer.Settings, problem))
  {
    return problem == "help" ? (Usage("render a scene with SSAO and bloom"), 0) : Usage(problem);
  }
  const Options& o = viewer.Settings;
  const bool offscreen = !o.Output.empty();
  if (!offscreen && !std::getenv("DISPLAY"))
  {
    return Usage("no display: pass --output FILE.png to render offscreen (or run under xvfb-run)");
  }

  vtkNew<vtkRenderer> renderer;
  viewer.Renderer = renderer;
  double radius = 0.0;
  if (o.Input.empty())
  {
    radius = PostFXDemo::BuildDefaultScene(renderer);
  }
  else
  {
    vtkSmartPointer<vtkPolyData> mesh = ReadMesh(o.Input, problem);
    if (!mesh)
    {
      std::cerr << "postfx-view: " << problem << "\n";
      return 1;
    }
    radius = PostFXDemo::BuildMeshScene(renderer, mesh, o.Up);
  }
  viewer.Passes.AO->SetRadius(o.Radius > 0.0 ? o.Radius : radius);
  viewer.Passes.Apply(renderer, o);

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
  std::cout << "keys: a = cycle AO (crytek/depth/hemisphere/horizon/off), b = cycle bloom (mipchain/seed/off), o = AO-only view, q = quit\n";
  window->Render();
  interactor->Start();
  return 0;
}
