# The file checks and readers on their own (GoogleTest, no OpenGL context):
# small good and damaged files written by the tests, and the shipped samples.
find_package(GTest REQUIRED)
set(data "${PROJECT_SOURCE_DIR}/Testing/Data")
set(out "${CMAKE_BINARY_DIR}/Testing/Temporary")
add_executable(PostFXDataFilesTests TestPostFXDataFiles.cxx)
target_compile_definitions(PostFXDataFilesTests PRIVATE
  "POSTFX_TEST_DATA_DIR=\"${data}\""
  "POSTFX_TEST_WORK_DIR=\"${out}/data-files\"")
target_link_libraries(PostFXDataFilesTests PRIVATE
  PostFXDataFiles VTK::CommonCore VTK::CommonDataModel GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(PostFXDataFilesTests TEST_PREFIX "PostFX.DataFiles." PROPERTIES LABELS "unit")

# Damaged files of every format get a one-line error naming the file and a
# non-zero exit, never a crash or a hang: the driver makes damaged
# copies of the samples and runs postfx-view on each (docs/user-guide.md).
if (POSTFX_BUILD_EXAMPLES)
  add_executable(postfx-damaged-files TestDamagedFiles.cxx)
  target_link_libraries(postfx-damaged-files PRIVATE
    VTK::CommonCore VTK::FiltersSources VTK::IOGeometry VTK::IOLegacy VTK::IOPLY)
  add_test(NAME PostFX.Viewer.DamagedFiles
    COMMAND postfx-damaged-files --viewer "$<TARGET_FILE:postfx-view>" --data "${data}"
      --work "${out}/damaged-files" --jobs 2 --timeout 90)
  # The limits catch hangs, not slowness: 150 s on an idle 2-core machine, more
  # than 400 s while CI's fresh Debian 13 and two other builds shared its cores.
  set_tests_properties(PostFX.Viewer.DamagedFiles PROPERTIES LABELS "stress;viewer" TIMEOUT 1800)
endif ()
