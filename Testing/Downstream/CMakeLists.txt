# A downstream project, as a user would write it: find_package(PostFX) and link.
cmake_minimum_required(VERSION 3.16)
project(PostFXDownstream LANGUAGES C CXX) # C: Debian's VTK config needs MPI::MPI_C
find_package(PostFX REQUIRED)
find_package(VTK REQUIRED COMPONENTS RenderingOpenGL2)
add_executable(downstream main.cxx)
target_link_libraries(downstream PRIVATE PostFX::RenderPasses VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS downstream MODULES VTK::RenderingOpenGL2)
