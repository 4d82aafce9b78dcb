// 1000 cycles of: create the chain (render steps -> Horizon SSAO -> MipChain
// bloom), render one frame of the default scene in a 64x64 window, release
// (SetPass(nullptr), ReleaseGraphicsResources) and destroy it. Nothing grows:
// - GL objects: the live textures, framebuffers, buffers, programs, shaders,
//   vertex arrays and queries (glIs* over every name handed out so far) after
//   the last cycle exceed those after cycle 100 by at most 2 of each kind (a
//   leak of one object per cycle would add 900); the count is shown to see a
//   deliberate leak of 8 textures. (Cycle 100, not earlier: VTK's mappers
//   create their reusable GPU timer queries, 2 each, once, around frame 100.)
// - memory: the heap bytes in use (allocated and not yet freed, as the
//   allocator counts them: glibc's mallinfo2, or AddressSanitizer's own count
//   under ASan, whose quarantine keeps freed blocks resident), sampled every
//   10 cycles from cycle 100 on: the median growth per cycle over those 90
//   windows is at most 1 KiB, a 27th of what leaking one released chain per
//   cycle adds (27 KiB). A median, because llvmpipe's own heap steps up by
//   1.5-8 MiB in a few windows at random, with no PostFX object made
//   (docs/stability.md); a leak adds to every window. A deliberate leak of
//   chain-sized blocks must show at its full size. Resident-set size and the
//   total growth are printed, not asserted: the first counts the allocator's
//   free lists and ASan's quarantine, the second llvmpipe's steps. Leaks
//   themselves are LeakSanitizer's job (scripts/asan-test.sh).
// - no pass reports being destroyed before ReleaseGraphicsResources, and no
//   other error or warning is printed, also when the last chain is released
//   by finalizing its window instead (the other documented way);
// - every 100th frame: no GL error, finite occlusion, not black.
#include "PostFXTestUtilities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtk_glew.h"

#include "PostFXDemoScene.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <malloc.h>
#include <string>
#include <unistd.h>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer's public allocator interface (<sanitizer/allocator_interface.h>,
// which GCC 12 does not install): bytes allocated and not yet freed.
extern "C" size_t __sanitizer_get_current_allocated_bytes();
#endif

namespace
{
constexpr int Cycles = 1000;
constexpr int Side = 64;
constexpr int ObjectSlack = 2;
constexpr double GrowthPerCycleBoundKiB = 1.0;
constexpr int SampleEvery = 10;

// GL objects alive in the window's context, counted by asking glIs* about
// every name up to the next one the driver hands out (Mesa reuses deleted
// buffer and program names but not texture or framebuffer names, so the next
// name alone would only show how many were ever made).
struct LiveObjects
{
  int Textures = 0, Framebuffers = 0, Buffers = 0, Programs = 0, Shaders = 0, VertexArrays = 0,
      Queries = 0;
  GLuint NextTexture = 0; // the highest name in use so far, plus one
};

LiveObjects CountLiveObjects(vtkRenderWindow* window)
{
  window->MakeCurrent();
  GLuint names[4];
  glGenTextures(1, names);
  glGenFramebuffers(1, names + 1);
  glGenBuffers(1, names + 2);
  names[3] = glCreateProgram(); // programs and shaders share their names
  glDeleteTextures(1, names);
  glDeleteFramebuffers(1, names + 1);
  glDeleteBuffers(1, names + 2);
  glDeleteProgram(names[3]);
  // Every other kind of name stays far below these (no kind is made more often).
  const GLuint limit = std::max({ names[0], names[1], names[2], names[3] }) + 64;
  LiveObjects live;
  live.NextTexture = names[0];
  for (GLuint name = 1; name < limit; ++name)
  {
    live.Textures += glIsTexture(name) ? 1 : 0;
    live.Framebuffers += glIsFramebuffer(name) ? 1 : 0;
    live.Buffers += glIsBuffer(name) ? 1 : 0;
    live.Programs += glIsProgram(name) ? 1 : 0;
    live.Shaders += glIsShader(name) ? 1 : 0;
    live.VertexArrays += glIsVertexArray(name) ? 1 : 0;
    live.Queries += glIsQuery(name) ? 1 : 0;
  }
  return live;
}

double Median(std::vector<double> values)
{
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

double MiB(double bytes)
{
  return bytes / (1024.0 * 1024.0);
}

// Heap bytes allocated and not yet freed, by whichever allocator is in use.
double HeapInUseMiB()
{
#if defined(__SANITIZE_ADDRESS__)
  return MiB(static_cast<double>(__sanitizer_get_current_allocated_bytes()));
#else
  const struct mallinfo2 info = mallinfo2();
  return MiB(static_cast<double>(info.uordblks + info.hblkhd)); // arenas + mmapped blocks
#endif
}

// Resident memory (printed only).
double ResidentMiB()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return MiB(resident * static_cast<double>(sysconf(_SC_PAGESIZE)));
}

// The chain of one cycle: render steps -> Horizon SSAO -> MipChain bloom.
struct Chain
{
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkPostFXSSAOPass> AO;
  vtkNew<vtkPostFXBloomPass> Bloom;
  explicit Chain(double radius)
  {
    this->AO->SetMethodToHorizon();
    this->AO->SetRadius(radius);
    this->AO->SetDelegatePass(this->Steps);
    this->Bloom->SetMethodToMipChain();
    this->Bloom->SetDelegatePass(this->AO);
  }
};

// One cycle; `check` adds the per-frame checks.
bool Cycle(vtkRenderer* renderer, double radius, bool check)
{
  Chain chain(radius);
  vtkPostFXSSAOPass* ao = chain.AO;
  vtkPostFXBloomPass* bloom = chain.Bloom;
  renderer->SetPass(bloom);
  vtkRenderWindow* window = renderer->GetRenderWindow();
  window->Render();
  bool ok = true;
  if (check)
  {
    const PostFXTest::Statistics s =
      PostFXTest::Measure(PostFXTest::Occlusion(ao), 0, 0, Side - 1, Side - 1);
    ok &= PostFXTest::CountGLErrors(window, "cycle") == 0;
    ok &= PostFXTest::Check(s.NonFinite == 0 && s.Max > 0.0, "finite occlusion, some of it");
    ok &= PostFXTest::Check(PostFXTest::MeanBrightness(window) > 0.05, "not black");
  }
  renderer->SetPass(nullptr);
  bloom->ReleaseGraphicsResources(window);
  return ok;
}

bool NoGrowth(const LiveObjects& now, const LiveObjects& early, int slack)
{
  return now.Textures <= early.Textures + slack && now.Framebuffers <= early.Framebuffers + slack &&
    now.Buffers <= early.Buffers + slack && now.Programs <= early.Programs + slack &&
    now.Shaders <= early.Shaders + slack && now.VertexArrays <= early.VertexArrays + slack &&
    now.Queries <= early.Queries + slack;
}

void PrintLive(const char* when, const LiveObjects& n)
{
  std::printf("%-22s live textures %d, framebuffers %d, buffers %d, programs %d, shaders %d, "
              "vertex arrays %d, queries %d (next texture name %u)\n",
    when, n.Textures, n.Framebuffers, n.Buffers, n.Programs, n.Shaders, n.VertexArrays, n.Queries,
    n.NextTexture);
}

// A deliberate leak of 8 textures must show in the count.
bool CountSeesALeak(vtkRenderWindow* window, const LiveObjects& before)
{
  window->MakeCurrent();
  GLuint leaked[8];
  glGenTextures(8, leaked);
  for (GLuint name : leaked)
  {
    glBindTexture(GL_TEXTURE_2D, name); // a generated name is an object once bound
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  const LiveObjects after = CountLiveObjects(window);
  glDeleteTextures(8, leaked);
  std::printf(
    "after leaking 8 textures on purpose: %d live (was %d)\n", after.Textures, before.Textures);
  return PostFXTest::Check(after.Textures == before.Textures + 8, "the count sees leaked textures");
}

// Leaking chain-sized blocks (27 KiB, what one released chain holds), 100 of
// them, must show in the heap count at (nearly) their full size.
bool HeapCountSeesALeak()
{
  constexpr size_t BlockBytes = 27 * 1024;
  constexpr size_t Blocks = 100;
  const double leakedMiB = MiB(static_cast<double>(Blocks * BlockBytes));
  const double before = HeapInUseMiB();
  std::vector<char*> leaked;
  for (size_t i = 0; i < Blocks; ++i)
  {
    leaked.push_back(new char[BlockBytes]());
  }
  const double growth = HeapInUseMiB() - before;
  for (char* block : leaked)
  {
    delete[] block;
  }
  std::printf("after leaking %zu blocks of 27 KiB (%.2f MiB) on purpose: heap %+.2f MiB\n", Blocks,
    leakedMiB, growth);
  return PostFXTest::Check(growth >= 0.95 * leakedMiB, "the heap count sees a leak at its size");
}

// A chain released by finalizing its window, not by the caller; a pass
// destroyed unreleased would report an error (counted by the caller).
void ReleasedByTheWindow()
{
  vtkNew<vtkRenderer> renderer;
  Chain chain(PostFXDemo::BuildDefaultScene(renderer));
  renderer->SetPass(chain.Bloom);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, Side, Side);
  window->Render();
  window->Finalize(); // releases the renderers' passes; the passes go at the end of the scope
}
}

int TestCreateRenderDestroyCycles(int, char*[])
{
  PostFXTest::MessageCounter messages;
  vtkNew<vtkRenderer> renderer;
  const double radius = PostFXDemo::BuildDefaultScene(renderer);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, Side, Side);

  bool ok = true;
  LiveObjects early;
  std::vector<double> heap, resident; // every SampleEvery cycles from cycle 100 on
  const auto start = std::chrono::steady_clock::now();
  for (int cycle = 1; cycle <= Cycles; ++cycle)
  {
    ok &= Cycle(renderer, radius, cycle % 100 == 0);
    if (cycle == 100)
    {
      early = CountLiveObjects(window);
    }
    if (cycle >= 100 && cycle % SampleEvery == 0)
    {
      heap.push_back(HeapInUseMiB());
      resident.push_back(ResidentMiB());
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const LiveObjects last = CountLiveObjects(window);
  PrintLive("after cycle 100:", early);
  PrintLive("after the last cycle:", last);
  std::vector<double> perCycleKiB; // growth per cycle in each window
  int steps = 0;
  for (size_t i = 1; i < heap.size(); ++i)
  {
    perCycleKiB.push_back(1024.0 * (heap[i] - heap[i - 1]) / SampleEvery);
    steps += heap[i] - heap[i - 1] > 0.5 ? 1 : 0;
  }
  const double medianKiB = Median(perCycleKiB);
  std::printf("%d cycles in %.1f s (%.1f ms each)\n", Cycles, seconds, 1000.0 * seconds / Cycles);
  std::printf(
    "heap in use %.2f MiB at cycle 100, %.2f MiB at cycle %d (%+.2f MiB, %d windows of %d "
    "cycles grew by more than 0.5 MiB); median growth %+.3f KiB a cycle (bound %.1f)\n",
    heap.front(), heap.back(), Cycles, heap.back() - heap.front(), steps, SampleEvery, medianKiB,
    GrowthPerCycleBoundKiB);
  std::printf("resident set %.2f MiB, then %.2f MiB (%+.2f MiB; printed, not asserted)\n",
    resident.front(), resident.back(), resident.back() - resident.front());
  ok &= PostFXTest::Check(NoGrowth(last, early, ObjectSlack), "no growth in live GL objects");
  ok &=
    PostFXTest::Check(medianKiB <= GrowthPerCycleBoundKiB, "no steady growth of the heap in use");
  ok &= CountSeesALeak(window, last);
  ok &= HeapCountSeesALeak();

  window = nullptr; // the cycles' window goes first
  ReleasedByTheWindow();
  std::printf("errors %d, warnings %d\n", messages.GetErrors(), messages.GetWarnings());
  ok &= PostFXTest::Check(messages.GetErrors() == 0 && messages.GetWarnings() == 0,
    "no pass destroyed unreleased, no other error or warning");
  return ok ? 0 : 1;
}
