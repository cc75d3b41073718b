# Off-screen rendering: OSMesa (llvmpipe) GL 4.5 core, GLSL from shaders/
# (the folder is a runtime argument of Renderer), PNG frames via libpng.
# Link only libOSMesa for GL: it exports the GL entry points itself, and
# libGL beside it would take them over and make every call a no-op.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)
# the tests read PNG files back with libpng: make PNG::PNG visible everywhere
# (unless a parent directory found it already, where it is visible anyway)
if(NOT TARGET PNG::PNG)
  find_package(PNG REQUIRED)
  set_target_properties(PNG::PNG PROPERTIES IMPORTED_GLOBAL TRUE)
endif()

add_library(myofem_render STATIC
  arrow_mesh.cpp
  frame.cpp
  frame_writer.cpp
  ground_plane.cpp
  gl_handles.cpp
  osmesa_context.cpp
  png_writer.cpp
  renderer.cpp
  shader_program.cpp
  transforms.cpp
)
add_library(myofem::render ALIAS myofem_render)
target_link_libraries(myofem_render
  PUBLIC Eigen3::Eigen myofem::util
  PRIVATE PkgConfig::OSMESA PNG::PNG Threads::Threads myofem::warnings)
