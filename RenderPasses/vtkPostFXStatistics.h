/**
 * @class   vtkPostFXStatistics
 * @brief   The work the PostFX passes did so far: the read-out for tests, benchmarks and tuning.
 *
 * GetStatistics() of vtkPostFXSSAOPass, vtkPostFXBloomPass, vtkPostFXGBufferPass
 * and vtkPostFXPass (which adds its effects and its capture) fills the fields
 * it knows; the others stay 0.
 * Counts grow from the pass's creation. Bloom's query answers arrive without
 * stalling, a frame or more late: vtkPostFXBloomPass::CollectStatistics()
 * waits for the last one. Not wrapped.
 */
#ifndef vtkPostFXStatistics_h
#define vtkPostFXStatistics_h

struct vtkPostFXStatistics
{
  ///@{
  /** AO: frames whose occlusion was computed, reused (nothing it depends on
   * changed), or skipped (no visible prop with a surface for AO). */
  int OcclusionComputations = 0;
  int ReusedOcclusions = 0;
  int SkippedOcclusions = 0;
  ///@}
  /** AO, progressive mode: frames averaged into the last occlusion (0 when off). */
  int AccumulatedFrames = 0;
  /** AO, temporal mode: frames in the last occlusion's history, counting its
   * own (1 right after a reset, 0 when off). */
  int TemporalFrames = 0;

  ///@{
  /** Bloom (MipChain): chains whose query was answered, and of those the ones
   * with nothing bright (the GPU skipped them). */
  int CountedChains = 0;
  int SkippedChains = 0;
  ///@}
  /** Bloom, fused: still frames that ran not even the brightness test. */
  int ReusedBrightnessTests = 0;
  /** Bloom: frames the CPU's luminance bound proved dark (bloom did nothing). */
  int FramesDarkByBound = 0;
  /** Bloom: frames folded into the AO's composite (vtkPostFXPass). */
  int FusedFrames = 0;
  /** Bloom: the last frame's luminance bound (infinity where it could not tell). */
  double LastLuminanceBound = 0.0;

  ///@{
  /** Capture: G-buffers captured, textures created (once each, or again after
   * ReleaseGraphicsResources), target size changes (once per viewport
   * resize), second depth layers peeled. */
  int Captures = 0;
  int TargetCreations = 0;
  int TargetResizes = 0;
  int Peels = 0;
  ///@}

  /** Shader programs built; grows only when a compile-time choice changes. */
  int ShaderBuilds = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkPostFXStatistics.h
