/**
 * @class   vtkPostFXMath
 * @brief   CPU-side math shared by the PostFX passes and their tests.
 *
 * The shaders get the same Projection terms as uniforms (from vtkPostFXQuad and
 * vtkPostFXGBufferPass), and these functions are their CPU twins, so a change
 * to one must be made to the other:
 * - ViewPositionAtDistance() is viewPosition() of
 *   shaders/vtkPostFXGBufferReadFS.glsl, which takes the stored depth code and
 *   turns it into the distance first (linearDepth(): 1/code, or code for
 *   parallel cameras);
 * - LinearDepth() is postfxViewDepthFromWindow() of
 *   shaders/vtkPostFXGBufferDepthCodeFS.glsl, the fallback for mapper shaders
 *   without a view-space position; ViewPosition() combines the two and has no
 *   GLSL twin (no shader rebuilds positions from window depth).
 * The unit tests check them against GLM's projection of the same camera.
 */
#ifndef vtkPostFXMath_h
#define vtkPostFXMath_h

#include "PostFXRenderPassesModule.h" // For export macro

#include <cstdint> // For uint32_t
#include <vector>  // For std::vector

class vtkMatrix4x4;

class POSTFXRENDERPASSES_EXPORT vtkPostFXMath
{
public:
  /**
   * The entries of an OpenGL projection matrix needed to turn a window-space
   * depth back into view space. Storing four numbers instead of a view-space
   * position keeps the G-buffer small and avoids losing precision far from the
   * origin (positions are never stored, only the 32-bit view depth).
   */
  struct Projection
  {
    double XScale = 1.0;   // P[0][0]
    double YScale = 1.0;   // P[1][1]
    double DepthA = -1.0;  // P[2][2]
    double DepthB = -1.0;  // P[2][3]
    double XCenter = 0.0;  // P[0][2] (perspective) or -P[0][3] (parallel)
    double YCenter = 0.0;  // P[1][2] (perspective) or -P[1][3] (parallel)
    bool Parallel = false; // P[3][3] == 1
  };

  /**
   * Extract the projection terms from a row-major view-to-clip matrix (as
   * vtkCamera::GetProjectionTransformMatrix(aspect, -1, 1) returns it).
   */
  static Projection ProjectionFromMatrix(vtkMatrix4x4* viewToClip);

  /**
   * Distance in front of the camera (positive, view units) of a window-space
   * depth in [0, 1] (OpenGL's default glDepthRange).
   */
  static double LinearDepth(const Projection& p, double windowDepth);

  /**
   * View-space position of the point seen at texture coordinate (u, v) in
   * [0, 1]^2 of the viewport with the given window-space depth.
   */
  static void ViewPosition(
    const Projection& p, double u, double v, double windowDepth, double position[3]);

  /** The same for a point at a known distance in front of the camera. */
  static void ViewPositionAtDistance(
    const Projection& p, double u, double v, double depth, double position[3]);

  /**
   * A size x size tile of random 2D unit vectors (2 floats per texel, row
   * major), the seed's "random map". Deterministic for a seed on every platform
   * (std::mt19937 is fully specified; no std distribution is used).
   */
  static std::vector<float> RandomUnitVectors(int size, uint32_t seed);
};

#endif
