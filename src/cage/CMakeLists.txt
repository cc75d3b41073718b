# myofem cage: a C3D20 cage swept along a user's muscle surface (the step
# from a polygon model to a simulated muscle), its deck and its scene
add_library(myofem_cage STATIC
  bone_attachment.cpp
  cage_builder.cpp
  cage_cache.cpp
  cage_containment.cpp
  cage_job.cpp
  cage_lattice.cpp
  cage_locator.cpp
  cage_report.cpp
  centreline.cpp
  centreline_fit.cpp
  closed_surface.cpp
  consistent_orientation.cpp
  deck_writer.cpp
  element_quality.cpp
  lattice_push.cpp
  level_points.cpp
  muscle_sizing.cpp
  polynomial_fit.cpp
  principal_axes.cpp
  scene_writer.cpp
  section_fit.cpp
  section_sampling.cpp
  section_twist.cpp
  surface_holes.cpp
  sweep_frame.cpp
  vertex_welding.cpp
  winding_number.cpp
)
add_library(myofem::cage ALIAS myofem_cage)
target_link_libraries(myofem_cage
  PUBLIC myofem::embed myofem::fem myofem::util Eigen3::Eigen
  PRIVATE myofem::contact myofem::muscle myofem::warnings)
