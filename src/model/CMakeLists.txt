# how a scene becomes the system that statics, modes, dynamics and the
# experiments solve: the model builder, the muscle's equations of motion (with
# and without a joint), the equilibrium strategy and the paper's experiments
add_library(myofem_model STATIC
  clip_recording.cpp
  correction_loads.cpp
  dynamics.cpp
  muscles_dynamics.cpp
  frame_clip.cpp
  jointed_muscle_system.cpp
  model.cpp
  model_memory.cpp
  multi_muscle_system.cpp
  muscles_equilibrium.cpp
  model_modes.cpp
  muscles_modes.cpp
  model_summary.cpp
  muscle_system.cpp
  muscle_elements.cpp
  multi_muscle_split.cpp
  muscle_contact_loads.cpp
  muscle_cubature.cpp
  muscle_reduction.cpp
  muscles_reduction.cpp
  muscle_trajectory.cpp
  quick_release.cpp
  rigid_restraints.cpp
  reduced_model.cpp
  reduced_model_cache.cpp
  kept_basis.cpp
  basis_key.cpp
  simulation_probe.cpp
  slack_tendon_tangent.cpp
  static_equilibrium.cpp
  static_solution.cpp
  tension_length.cpp
  trajectory_sample.cpp
  training_basis.cpp
)
add_library(myofem::model ALIAS myofem_model)
target_link_libraries(myofem_model
  PUBLIC myofem::scene myofem::solve myofem::contact myofem::embed myofem::muscle myofem::rigid myofem::fem
    myofem::util Eigen3::Eigen
  PRIVATE myofem::warnings)
