add_subdirectory(Cxx)
add_subdirectory(Unit)

# find_package(PostFX) from an installed tree works for a downstream project.
add_test(NAME PostFX.DownstreamFindPackage
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Downstream
    -DWORK_DIR=${CMAKE_BINARY_DIR}/downstream-test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/Downstream/RunDownstream.cmake)
set_tests_properties(PostFX.DownstreamFindPackage PROPERTIES LABELS "install" TIMEOUT 600)
