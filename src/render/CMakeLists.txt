# Off-screen rendering: OSMesa (llvmpipe) GL 4.5 core, GLSL from shaders/
# (the folder is a runtime argument of Renderer), PNG frames via libpng.
# libOSMesa is not linked: osmesa_library.cpp opens it with dlopen at the
# first OSMesa context (loading it and libLLVM costs every process ~60 ms, and
# most commands never draw), by the SONAME read here from the library that
# pkg-config names. Never libGL: its entry points would do nothing.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)
find_library(MYOFEM_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} ${OSMESA_LIBDIR} REQUIRED)
execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${MYOFEM_OSMESA_LIBRARY}
  OUTPUT_VARIABLE osmesa_dynamic_section RESULT_VARIABLE osmesa_objdump_result ERROR_QUIET)
string(REGEX MATCH "SONAME +([^ \n]+)" osmesa_soname_line "${osmesa_dynamic_section}")
if(NOT osmesa_objdump_result EQUAL 0 OR NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "cannot read the SONAME of ${MYOFEM_OSMESA_LIBRARY} with '${CMAKE_OBJDUMP} -p'")
endif()
set(MYOFEM_OSMESA_SONAME "${CMAKE_MATCH_1}" CACHE INTERNAL "the SONAME myofem dlopens for OSMesa")
message(STATUS "OSMesa: ${MYOFEM_OSMESA_LIBRARY}, loaded at run time as ${MYOFEM_OSMESA_SONAME}")
find_package(Threads REQUIRED)
# the tests read PNG files back with libpng: make PNG::PNG visible everywhere
# (unless a parent directory found it already, where it is visible anyway)
if(NOT TARGET PNG::PNG)
  find_package(PNG REQUIRED)
  set_target_properties(PNG::PNG PROPERTIES IMPORTED_GLOBAL TRUE)
endif()

# Text (the overlay, contact sheets) is rasterised by FreeType from an
# outline font found here, at build time: DejaVu Sans of Debian's
# fonts-dejavu-core (tools/setup.sh installs it), or -DMYOFEM_FONT_FILE=...
find_package(Freetype REQUIRED)
find_file(MYOFEM_FONT_FILE NAMES DejaVuSans.ttf
  PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/TTF /usr/share/fonts/dejavu
  DOC "the TrueType font the overlay's text is drawn in" REQUIRED)
message(STATUS "Font: ${MYOFEM_FONT_FILE}")

add_library(myofem_render STATIC
  arrow_mesh.cpp
  arrow_pass.cpp
  canvas.cpp
  color_bar_pass.cpp
  color_map.cpp
  color_map_tables.cpp
  contact_sheet.cpp
  contact_shadow_pass.cpp
  coverage_tiles.cpp
  draw_list.cpp
  frame.cpp
  frame_lights.cpp
  frame_validation.cpp
  frame_writer.cpp
  gl_handles.cpp
  gl_utils.cpp
  ground_pass.cpp
  ground_plane.cpp
  line_pass.cpp
  osmesa_context.cpp
  osmesa_library.cpp
  overlay_layout.cpp
  plot_pass.cpp
  png_writer.cpp
  renderer.cpp
  resolve_pass.cpp
  shader_program.cpp
  shadow_pass.cpp
  surface_pass.cpp
  text_pass.cpp
  text_rasterizer.cpp
  transforms.cpp
)
add_library(myofem::render ALIAS myofem_render)
target_link_libraries(myofem_render
  PUBLIC Eigen3::Eigen myofem::util
  PRIVATE PNG::PNG Freetype::Freetype Threads::Threads ${CMAKE_DL_LIBS} myofem::warnings)
# the OSMesa and GL headers only (gl_api.hpp), and the library to open
target_include_directories(myofem_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_options(myofem_render PRIVATE ${OSMESA_CFLAGS_OTHER})
target_compile_definitions(myofem_render PRIVATE MYOFEM_OSMESA_SONAME="${MYOFEM_OSMESA_SONAME}"
  MYOFEM_FONT_FILE="${MYOFEM_FONT_FILE}")
