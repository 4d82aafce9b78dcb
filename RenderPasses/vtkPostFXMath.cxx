#include "vtkPostFXMath.h"

#include "vtkMath.h"
#include "vtkMatrix4x4.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <random>

//------------------------------------------------------------------------------
vtkPostFXMath::Projection vtkPostFXMath::ProjectionFromMatrix(vtkMatrix4x4* m)
{
  Projection p;
  p.XScale = m->GetElement(0, 0);
  p.YScale = m->GetElement(1, 1);
  p.DepthA = m->GetElement(2, 2);
  p.DepthB = m->GetElement(2, 3);
  p.Parallel = m->GetElement(3, 3) != 0.0;
  if (p.Parallel)
  {
    p.XCenter = -m->GetElement(0, 3);
    p.YCenter = -m->GetElement(1, 3);
  }
  else
  {
    p.XCenter = m->GetElement(0, 2);
    p.YCenter = m->GetElement(1, 2);
  }
  return p;
}

//------------------------------------------------------------------------------
double vtkPostFXMath::LinearDepth(const Projection& p, double windowDepth)
{
  const double ndcZ = 2.0 * windowDepth - 1.0;
  if (p.Parallel)
  {
    // ndcZ = A z + B with z = -depth
    return (p.DepthB - ndcZ) / p.DepthA;
  }
  // ndcZ = (A z + B) / (-z) with z = -depth
  return p.DepthB / (p.DepthA + ndcZ);
}

//------------------------------------------------------------------------------
void vtkPostFXMath::ViewPosition(
  const Projection& p, double u, double v, double windowDepth, double position[3])
{
  ViewPositionAtDistance(p, u, v, LinearDepth(p, windowDepth), position);
}

//------------------------------------------------------------------------------
void vtkPostFXMath::ViewPositionAtDistance(
  const Projection& p, double u, double v, double depth, double position[3])
{
  // Line for line viewPosition() of vtkPostFXGBufferReadFS.glsl.
  const glm::dvec2 uv(u, v), center(p.XCenter, p.YCenter), scale(p.XScale, p.YScale);
  const glm::dvec2 xy = (2.0 * uv - 1.0 + center) / scale;
  const glm::dvec3 result(p.Parallel ? xy : xy * depth, -depth);
  std::copy_n(glm::value_ptr(result), 3, position);
}

//------------------------------------------------------------------------------
std::vector<float> vtkPostFXMath::RandomUnitVectors(int size, uint32_t seed)
{
  size = std::max(size, 1);
  std::mt19937 engine(seed);
  std::vector<float> texels(static_cast<size_t>(size) * size * 2);
  for (size_t i = 0; i < texels.size(); i += 2)
  {
    // 32 random bits -> angle in [0, 2 pi): every direction equally likely.
    const double angle = 2.0 * vtkMath::Pi() * (static_cast<double>(engine()) / 4294967296.0);
    texels[i] = static_cast<float>(std::cos(angle));
    texels[i + 1] = static_cast<float>(std::sin(angle));
  }
  return texels;
}
