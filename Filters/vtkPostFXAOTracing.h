/**
 * Internal to PostFX::Filters (not installed): what the reference AO
 * filters share, vtkPostFXReferenceAO (the scene's triangles),
 * vtkPostFXScreenSpaceReferenceAO (the G-buffer's visible surface) and
 * vtkPostFXVolumeReferenceAO (a volume's isosurface): the random numbers, the
 * tangent frame, the Embree BVH of a triangle mesh, the occlusion rays of one
 * point and the camera rays that find the points. See docs/algorithms.md, "Reference ambient
 * occlusion".
 */
#ifndef vtkPostFXAOTracing_h
#define vtkPostFXAOTracing_h

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIndent.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

// Embree 3 or 4, whichever CMake found (POSTFX_EMBREE_MAJOR): the include
// folder and the context argument of the ray queries differ (TraceRay below).
#if POSTFX_EMBREE_MAJOR >= 4
#include <embree4/rtcore.h>
#else
#include <embree3/rtcore.h>
#endif
#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace vtkPostFXAOTracing
{
using glm::dvec3;

inline double MaxAbs(const dvec3& a)
{
  return std::max({ std::abs(a.x), std::abs(a.y), std::abs(a.z) });
}

/**
 * SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number
 * generators", OOPSLA 2014): a 64-bit counter stepped by an odd constant, each
 * value passed through a bijective mixing function. Fully specified integer
 * arithmetic, so a seed gives the same numbers with every compiler and library.
 */
class SplitMix64
{
public:
  explicit SplitMix64(std::uint64_t state)
    : State(state)
  {}

  static std::uint64_t Mix(std::uint64_t z)
  {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  /** Uniform in [0, 1): the top 53 bits, which a double holds exactly. */
  double NextDouble()
  {
    this->State += 0x9E3779B97F4A7C15ull;
    return static_cast<double>(Mix(this->State) >> 11) * 0x1.0p-53;
  }

private:
  std::uint64_t State;
};

/**
 * The tangent frame of the unit vector n: the columns (t, b, n) are a
 * right-handed orthonormal basis, stable for every n (Duff et al., "Building an
 * Orthonormal Basis, Revisited", JCGT 2017); it maps tangent space (z along n)
 * to world space.
 */
inline glm::dmat3 TangentFrame(const dvec3& n)
{
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  const dvec3 t(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
  const dvec3 b(c, sign + n.y * n.y * a, -n.y);
  return glm::dmat3(t, b, n);
}

/** The scene's opaque triangles in world coordinates, merged into one mesh. */
struct TriangleMesh
{
  std::vector<glm::vec3> Points;     // Embree's RTC_FORMAT_FLOAT3 vertices
  std::vector<glm::uvec3> Triangles; // and RTC_FORMAT_UINT3 triangles

  /** Appends the polygons and strips of the polydata; false if indices would overflow. */
  bool Append(vtkPolyData* input, vtkMatrix4x4* toWorld)
  {
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(input);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    vtkPolyData* triangles = triangulate->GetOutput();
    vtkPoints* points = triangles->GetPoints();
    if (!points || triangles->GetNumberOfPolys() == 0)
    {
      return true;
    }
    const vtkIdType first = static_cast<vtkIdType>(this->Points.size());
    const vtkIdType count = points->GetNumberOfPoints();
    if (first + count > std::numeric_limits<std::uint32_t>::max())
    {
      return false;
    }
    std::vector<bool> finite(count);
    for (vtkIdType k = 0; k < count; ++k)
    {
      double local[4] = { 0.0, 0.0, 0.0, 1.0 };
      glm::dvec4 world;
      points->GetPoint(k, local);
      toWorld->MultiplyPoint(local, glm::value_ptr(world));
      const glm::vec3 point(dvec3(world) / world.w);
      this->Points.push_back(point);
      finite[k] = std::isfinite(point.x) && std::isfinite(point.y) && std::isfinite(point.z);
    }
    // Triangles with a NaN or infinite vertex are left out: they have no
    // meaningful surface and Embree's results on them are unspecified.
    auto cell = vtk::TakeSmartPointer(triangles->GetPolys()->NewIterator());
    for (cell->GoToFirstCell(); !cell->IsDoneWithTraversal(); cell->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      cell->GetCurrentCell(size, ids);
      if (size == 3 && finite[ids[0]] && finite[ids[1]] && finite[ids[2]])
      {
        this->Triangles.emplace_back(first + ids[0], first + ids[1], first + ids[2]);
      }
    }
    return true;
  }

  dvec3 Vertex(std::uint32_t triangle, int corner) const
  {
    return dvec3(this->Points[this->Triangles[triangle][corner]]);
  }
};

/** Embree's device and BVH for one run, released when the run ends. */
class EmbreeScene
{
public:
  EmbreeScene() = default;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  ~EmbreeScene()
  {
    if (this->Scene)
    {
      rtcReleaseScene(this->Scene);
    }
    if (this->Device)
    {
      rtcReleaseDevice(this->Device);
    }
  }

  /** Builds the BVH of the mesh; on failure returns false with Error set. */
  bool Build(const TriangleMesh& mesh)
  {
    this->Device = rtcNewDevice(nullptr);
    if (!this->Device)
    {
      this->Error =
        "rtcNewDevice failed, Embree error " + std::to_string(rtcGetDeviceError(nullptr));
      return false;
    }
    rtcSetDeviceErrorFunction(
      this->Device,
      [](void* user, RTCError, const char* message) {
        auto* error = static_cast<std::string*>(user);
        if (error->empty())
        {
          *error = message ? message : "unknown Embree error";
        }
      },
      &this->Error);

    this->Scene = rtcNewScene(this->Device);
    // A reference favours accuracy and trace speed over build time.
    rtcSetSceneFlags(this->Scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(this->Scene, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geometry = rtcNewGeometry(this->Device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // GLM's vectors are packed (no SIMD alignment is requested), so the mesh's
    // arrays are Embree's buffers as they are.
    static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::uvec3) == 12, "unpadded GLM vectors");
    void* vertices = rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
      sizeof(glm::vec3), mesh.Points.size());
    void* indices = rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
      sizeof(glm::uvec3), mesh.Triangles.size());
    if (vertices && indices)
    {
      std::copy(mesh.Points.begin(), mesh.Points.end(), static_cast<glm::vec3*>(vertices));
      std::copy(mesh.Triangles.begin(), mesh.Triangles.end(), static_cast<glm::uvec3*>(indices));
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(this->Scene, geometry);
    rtcReleaseGeometry(geometry); // the scene holds it now
    rtcCommitScene(this->Scene);
    return this->Error.empty();
  }

  RTCScene Get() const { return this->Scene; }
  const std::string& GetError() const { return this->Error; }

private:
  RTCDevice Device = nullptr;
  RTCScene Scene = nullptr;
  std::string Error;
};

inline void SetRay(RTCRay& ray, const dvec3& origin, const dvec3& direction, double tfar)
{
  ray.org_x = static_cast<float>(origin.x);
  ray.org_y = static_cast<float>(origin.y);
  ray.org_z = static_cast<float>(origin.z);
  ray.tnear = 0.0f;
  ray.dir_x = static_cast<float>(direction.x);
  ray.dir_y = static_cast<float>(direction.y);
  ray.dir_z = static_cast<float>(direction.z);
  ray.time = 0.0f;
  ray.tfar = static_cast<float>(tfar);
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
}

// Embree 4 dropped the intersection context argument.
#if POSTFX_EMBREE_MAJOR >= 4
/// The nearest hit along `rayHit.ray`.
inline void Intersect(RTCScene scene, RTCRayHit& rayHit)
{
  rtcIntersect1(scene, &rayHit);
}
/// Whether anything lies along `ray`: Embree sets its tfar to -inf if so.
inline void Occluded(RTCScene scene, RTCRay& ray)
{
  rtcOccluded1(scene, &ray);
}
#else
/// An Embree 3 context with its defaults.
struct DefaultContext
{
  DefaultContext() { rtcInitIntersectContext(&this->Context); }
  RTCIntersectContext Context;
};
/// The nearest hit along `rayHit.ray`.
inline void Intersect(RTCScene scene, RTCRayHit& rayHit)
{
  DefaultContext c;
  rtcIntersect1(scene, &c.Context, &rayHit);
}
/// Whether anything lies along `ray`: Embree sets its tfar to -inf if so.
inline void Occluded(RTCScene scene, RTCRay& ray)
{
  DefaultContext c;
  rtcOccluded1(scene, &c.Context, &ray);
}
#endif

/**
 * The occlusion rays of one point: `rays` cosine-distributed directions about
 * the unit `normal` from `start` (already lifted off the surface), each
 * tested for a hit within `radius`; returns the number of rays that hit. The
 * random sequence is the pixel's own, from (seed, pixel).
 */
inline int CountOccludingRays(RTCScene scene, const dvec3& start, const dvec3& normal,
  double radius, int rays, unsigned int seed, vtkIdType pixel)
{
  const glm::dmat3 frame = TangentFrame(normal);
  SplitMix64 random(SplitMix64::Mix(SplitMix64::Mix(seed) + static_cast<std::uint64_t>(pixel)));
  int hits = 0;
  for (int k = 0; k < rays; ++k)
  {
    // Malley's method: a uniform point (r cos phi, r sin phi) of the unit
    // disk, lifted to the hemisphere, is distributed as cos(theta) / pi.
    const double u1 = random.NextDouble();
    const double u2 = random.NextDouble();
    const double r = std::sqrt(u1);
    const double phi = 2.0 * vtkMath::Pi() * u2;
    const dvec3 w = frame * dvec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(1.0 - u1));
    RTCRay ray;
    SetRay(ray, start, w, radius);
    Occluded(scene, ray);
    hits += ray.tfar < 0.0f; // Embree sets tfar to -inf when something is hit
  }
  return hits;
}

/** Traces one pixel: its primary ray, then the occlusion rays from the point it hits. */
struct PixelTracer
{
  RTCScene Scene;
  const TriangleMesh* Mesh;
  double NDCToWorld[16];
  int Width;
  int Height;
  double Radius;
  int Rays;
  unsigned int Seed;

  /** The camera's rays through the pixel centres of a width x height image. */
  void SetCamera(vtkCamera* camera, int width, int height)
  {
    vtkMatrix4x4* worldToNDC =
      camera->GetCompositeProjectionTransformMatrix(static_cast<double>(width) / height, -1.0, 1.0);
    vtkMatrix4x4::Invert(worldToNDC->GetData(), this->NDCToWorld);
    this->Width = width;
    this->Height = height;
  }

  /**
   * World position of the normalized device coordinates (x, y, z). The product
   * is VTK's, like the inverse: GLM's mat4 * vec4 adds the four terms pairwise,
   * which would move the rays by an ulp (docs/design.md, "Dependencies").
   */
  dvec3 Unproject(double x, double y, double z) const
  {
    const double ndc[4] = { x, y, z, 1.0 };
    glm::dvec4 world;
    vtkMatrix4x4::MultiplyPoint(this->NDCToWorld, ndc, glm::value_ptr(world));
    return dvec3(world) / world.w;
  }

  void Trace(vtkIdType pixel, float& occlusion, unsigned char& covered) const
  {
    const int i = static_cast<int>(pixel % this->Width);
    const int j = static_cast<int>(pixel / this->Width);
    const double x = 2.0 * (i + 0.5) / this->Width - 1.0;
    const double y = 2.0 * (j + 0.5) / this->Height - 1.0;
    // From the near to the far clipping plane, as the GPU sees it.
    const dvec3 origin = this->Unproject(x, y, -1.0);
    const dvec3 segment = this->Unproject(x, y, 1.0) - origin;
    const double length = glm::length(segment);
    if (!(length > 0.0) || !std::isfinite(length))
    {
      return;
    }
    const dvec3 direction = glm::normalize(segment);

    RTCRayHit primary;
    SetRay(primary.ray, origin, direction, length);
    primary.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    primary.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    Intersect(this->Scene, primary);
    if (primary.hit.geomID == RTC_INVALID_GEOMETRY_ID)
    {
      return;
    }
    covered = 1;

    const dvec3 geometric(primary.hit.Ng_x, primary.hit.Ng_y, primary.hit.Ng_z);
    const double normalLength = glm::length(geometric);
    if (!(normalLength > 0.0) || this->Radius <= 0.0)
    {
      return; // no usable normal, or no radius: no occlusion
    }
    // Unit length, turned to face the viewer (the sign taken before scaling).
    const double facing = glm::dot(geometric, direction) > 0.0 ? -1.0 : 1.0;
    const dvec3 normal = (facing / normalLength) * geometric;
    const double t = primary.ray.tfar;
    const dvec3 p = origin + t * direction;

    // Lift the occlusion rays off the surface so that they cannot hit the
    // triangle they start on. Embree works in float: the hit point, and each
    // ray's test against its own triangle, are off by about a float ulp
    // (2^-23 relative) of the coordinates involved: p, the distance travelled
    // from the camera, and the triangle's vertices relative to p (a large
    // triangle is only as precise as its corners). Self-hits were measured to
    // start below 2^-23 times that scale (planes far from the origin, huge
    // triangles); 2^-20 leaves a factor 8. The 1e-4 Radius term covers scenes
    // where all of those are tiny. Geometry closer to p than epsilon is
    // ignored, a change in AO of order epsilon / Radius.
    double scale = std::max(MaxAbs(p), t);
    for (int corner = 0; corner < 3; ++corner)
    {
      scale = std::max(scale, MaxAbs(this->Mesh->Vertex(primary.hit.primID, corner) - p));
    }
    const double epsilon = 1e-4 * this->Radius + 0x1.0p-20 * scale;
    const dvec3 start = p + epsilon * normal;

    const int hits =
      CountOccludingRays(this->Scene, start, normal, this->Radius, this->Rays, this->Seed, pixel);
    occlusion = static_cast<float>(static_cast<double>(hits) / this->Rays);
  }
};

/** PrintSelf's line for an object setting, "(none)" rather than a null address. */
inline void PrintObject(std::ostream& os, vtkIndent indent, const char* name, vtkObject* object)
{
  os << indent << name << ": ";
  if (object)
  {
    os << object << "\n";
  }
  else
  {
    os << "(none)\n";
  }
}
}

#endif
