# postfx-view behaves as documented: it renders the default scene and shared
# meshes to PNG and EXR, and rejects bad flags and unreadable files clearly.
set(out "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(data "${PROJECT_SOURCE_DIR}/Testing/Data")
# postfx_viewer_test(NAME EXIT_CODE [IMAGE FILE] [OUTPUT REGEX] ARGS "..."):
# IMAGE renders to Testing/Temporary/FILE (--output) and checks it was written.
function (postfx_viewer_test name rc)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "OUTPUT;IMAGE" "ARGS")
  if (arg_IMAGE)
    set(arg_FILE "${out}/${arg_IMAGE}")
    set(arg_ARGS "${arg_ARGS} --output ${arg_FILE}")
  endif ()
  add_test(NAME PostFX.Viewer.${name}
    COMMAND "${CMAKE_COMMAND}" "-DVIEWER=$<TARGET_FILE:postfx-view>" "-DARGS=${arg_ARGS}"
      "-DEXPECT_RC=${rc}" "-DEXPECT_OUTPUT=${arg_OUTPUT}" "-DEXPECT_FILE=${arg_FILE}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunViewer.cmake")
  set_tests_properties(PostFX.Viewer.${name} PROPERTIES LABELS "viewer")
endfunction ()

postfx_viewer_test(DefaultSceneToPNG 0 IMAGE viewer-default.png OUTPUT "wrote" ARGS "--size 320x240")
postfx_viewer_test(DepthOnlyToEXR 0 IMAGE viewer-depth.exr OUTPUT "wrote" ARGS "--ao depth --bloom off --size 160x120")
postfx_viewer_test(BunnyAOOnly 0 IMAGE viewer-bunny.png ARGS "--input ${data}/meshes/bunny.ply --ao-only --size 200x150")
postfx_viewer_test(HelpPrintsUsage 0 ARGS "--help" OUTPUT "usage: postfx-view .*--no-fxaa")
add_test(NAME PostFX.Viewer.UsageQuotedInDocs
  COMMAND "${CMAKE_COMMAND}" "-DVIEWER=$<TARGET_FILE:postfx-view>"
    "-DDOCS=${PROJECT_SOURCE_DIR}/README.md;${PROJECT_SOURCE_DIR}/docs/user-guide.md"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckUsageQuoted.cmake")
set_tests_properties(PostFX.Viewer.UsageQuotedInDocs PROPERTIES LABELS "viewer")
postfx_viewer_test(DefaultSceneWithoutFXAA 0 IMAGE viewer-no-fxaa.png OUTPUT "wrote" ARGS "--no-fxaa --size 160x120")
postfx_viewer_test(HorseVTPWithFXAA 0 IMAGE viewer-horse.png ARGS "--input ${data}/meshes/horse.vtp --up z --fxaa --size 200x150")
postfx_viewer_test(CowOBJ 0 IMAGE viewer-cow.png ARGS "--input ${data}/meshes/cow.obj --size 200x150")
postfx_viewer_test(RejectsUnknownFlag 2 ARGS "--glow 3" OUTPUT "unknown flag '--glow'")
postfx_viewer_test(RejectsBadAOMethod 2 ARGS "--ao hbao" OUTPUT "unknown --ao 'hbao'")
postfx_viewer_test(RejectsBadSize 2 ARGS "--size 0x10" OUTPUT "bad --size")
postfx_viewer_test(RejectsMissingFile 1 ARGS "--input ${out}/no-such-mesh.ply --output ${out}/x.png"
  OUTPUT "cannot open")
postfx_viewer_test(RejectsUnsupportedType 1 ARGS "--input ${CMAKE_CURRENT_SOURCE_DIR}/RunViewer.cmake --output ${out}/x.png"
  OUTPUT "unsupported file type")
postfx_viewer_test(RejectsUnwritableOutput 1 ARGS "--size 32x32 --output /nonexistent-dir/x.png"
  OUTPUT "cannot write")

# Volumes: every supported format in Testing/Data, presets, a mesh inside, bad input.
postfx_viewer_test(HeadsqBoneVolume 0 IMAGE viewer-headsq.png OUTPUT "wrote" ARGS "--input ${data}/volumes/headsq/quarter.1 --up -z --tf bone --ao horizon --size 160x120")
postfx_viewer_test(MRHeadMHD 0 IMAGE viewer-mr.png ARGS "--input ${data}/volumes/HeadMRVolume.mhd --tf skin --size 160x120")
postfx_viewer_test(MRHeadVolumeOcclusion 0 IMAGE viewer-mr-occlusion.png OUTPUT "wrote" ARGS "--input ${data}/volumes/HeadMRVolume.mhd --tf skin --volume-occlusion 8 --size 160x120")
postfx_viewer_test(RejectsFractionalVolumeOcclusion 2 ARGS "--volume-occlusion 2.5" OUTPUT "bad --volume-occlusion '2.5'")
postfx_viewer_test(HydrogenVTIWithPoints 0 IMAGE viewer-hydrogen.png ARGS "--input ${data}/volumes/hydrogen.vti --tf points:0.1:0,0.5:0.6,1:0.9 --size 160x120")
postfx_viewer_test(CarotidLegacyVTKMIP 0 IMAGE viewer-carotid.png OUTPUT "no surface" ARGS "--input ${data}/volumes/carotid.vtk --blend mip --size 160x120")
postfx_viewer_test(VolumeWithMeshAndIso 0 IMAGE viewer-mixed.png ARGS "--input ${data}/volumes/ironProt.vtk --input ${data}/meshes/bunny.ply --tf soft --iso 128 --size 160x120")
postfx_viewer_test(RejectsBadTransferFunction 1 ARGS "--input ${data}/volumes/hydrogen.vti --tf neon --output ${out}/x.png"
  OUTPUT "unknown transfer function 'neon'")
postfx_viewer_test(RejectsBadOpacityPoint 1 ARGS "--input ${data}/volumes/hydrogen.vti --tf points:0.5:2 --output ${out}/x.png"
  OUTPUT "bad transfer-function point")
postfx_viewer_test(RejectsBadBlend 2 ARGS "--blend xray" OUTPUT "bad --blend 'xray'")
postfx_viewer_test(RejectsIsoWithoutVolume 1 ARGS "--iso 3 --output ${out}/x.png" OUTPUT "--iso needs a volume")
postfx_viewer_test(RejectsTwoVolumes 1 ARGS "--input ${data}/volumes/hydrogen.vti --input ${data}/volumes/carotid.vtk --output ${out}/x.png"
  OUTPUT "one volume at a time")

# The damaged-files stress test (PostFX.Viewer.DamagedFiles) is in DataFiles/Testing,
# beside the file checks it exercises through postfx-view.
