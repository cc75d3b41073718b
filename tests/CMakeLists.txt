find_package(GTest REQUIRED)
include(GoogleTest)

# one test binary per pipeline stage, mirroring src/
set(MYOFEM_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

function(myofem_add_test_binary name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main myofem::warnings)
  target_compile_definitions(${name} PRIVATE
    MYOFEM_TEST_DATA_DIR="${MYOFEM_TEST_DATA_DIR}"
    MYOFEM_EXECUTABLE="$<TARGET_FILE:myofem>"
    MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${MYOFEM_TEST_TIMEOUT})
endfunction()

myofem_add_test_binary(test_fem
  SOURCES
    fem/test_hex20.cpp
    fem/test_element_matrices.cpp
    fem/test_box_mesh.cpp
    fem/test_inp_reader.cpp
    fem/test_inp_syntax.cpp
    fem/test_nonlinear_elasticity.cpp
    fem/test_sparse_assembler.cpp
    fem/test_boundary_faces.cpp
    fem/test_nodal_stress.cpp
  LIBS myofem::fem)

myofem_add_test_binary(test_muscle
  SOURCES muscle/test_zajac_curves.cpp muscle/test_fiber_bundle.cpp muscle/test_series_split.cpp
          muscle/test_activation.cpp muscle/test_nodal_fiber_field.cpp muscle/test_tendon_segment.cpp
          muscle/test_tendon_damping.cpp
  LIBS myofem::muscle myofem::fem)

myofem_add_test_binary(test_rigid
  SOURCES rigid/test_hinge_joint.cpp
  LIBS myofem::rigid)

myofem_add_test_binary(test_solve
  SOURCES
    solve/test_patch.cpp
    solve/test_modes.cpp
    solve/test_linearised_modes.cpp
    solve/test_cantilever.cpp
    solve/test_cvode_integrator.cpp
    solve/test_step_orders.cpp
    solve/test_sparse_cholesky.cpp
    solve/test_compressed_pattern.cpp
    solve/test_block_diagonal_pattern.cpp
    solve/test_growing_pattern.cpp
    solve/test_rigid_motions.cpp
    solve/test_singular_pivot.cpp
    solve/test_projected_system.cpp
    solve/test_symmetric_part.cpp
    solve/test_growing_projection.cpp
    solve/test_cvode_failure.cpp
    solve/test_custom_linear_solver.cpp
    solve/test_nonnegative_least_squares.cpp
    solve/test_fit_cubature.cpp
    solve/test_vector_kernels.cpp
    solve/test_snapshot_pod.cpp
  LIBS myofem::model myofem::solve myofem::fem)

myofem_add_test_binary(test_model
  SOURCES
    model/test_build_model.cpp
    model/test_muscle_system.cpp
    model/test_jointed_muscle_system.cpp
    model/test_multi_muscle_system.cpp
    model/test_muscles_scene.cpp
    model/test_model_results.cpp
    model/test_reduced_model.cpp
    model/test_muscles_reduction.cpp
    model/test_muscle_cubature.cpp
    model/test_training_basis.cpp
    model/test_slack_tendon_tangent.cpp
    model/test_subspace_steps.cpp
    model/test_kept_basis.cpp
    model/test_basis_key.cpp
    model/test_correction_loads.cpp
    model/test_arm_flexion_scene.cpp
  LIBS myofem::model myofem::scene myofem::solve myofem::fem)

myofem_add_test_binary(test_embed
  SOURCES embed/test_embedding.cpp embed/test_point_location.cpp embed/test_surface_loading.cpp embed/test_fiber_tangents.cpp
  LIBS myofem::embed myofem::fem)

myofem_add_test_binary(test_contact
  SOURCES contact/test_analytic_distances.cpp contact/test_mesh_distance.cpp contact/test_contact_set.cpp
          contact/test_point_triangle_distance.cpp contact/test_muscle_contact.cpp contact/test_blended_penalty.cpp
  LIBS myofem::contact myofem::embed myofem::fem)

myofem_add_test_binary(test_render
  SOURCES render/test_renderer.cpp render/test_png_writer.cpp render/test_frame_writer.cpp
          render/test_transforms.cpp render/test_arrow_mesh.cpp render/test_ground_plane.cpp
          render/test_overlay.cpp render/test_shading.cpp
  LIBS myofem::render PNG::PNG)

find_package(Threads REQUIRED)
myofem_add_test_binary(test_util
  SOURCES util/test_atomic_file.cpp util/test_settings_fields.cpp util/test_number_format.cpp
  LIBS myofem::util Threads::Threads Eigen3::Eigen)

myofem_add_test_binary(test_io
  SOURCES io/test_csv_table.cpp io/test_json_value.cpp io/test_integrator_stats_line.cpp
  LIBS myofem::io myofem::util Eigen3::Eigen)

myofem_add_test_binary(test_scene
  SOURCES scene/test_scene.cpp scene/test_scene_fingerprint.cpp scene/test_read_mesh.cpp scene/test_read_material.cpp
          scene/test_read_simulation.cpp scene/test_read_muscle.cpp scene/test_read_joint.cpp
          scene/test_read_collider.cpp scene/test_read_view.cpp scene/test_movie_keys.cpp scene/test_read_muscles.cpp
          scene/test_read_reduction.cpp
  LIBS myofem::scene tomlplusplus::tomlplusplus)

myofem_add_test_binary(test_app
  SOURCES
    app/test_cli_errors.cpp
    app/test_frog_mesh.cpp
    app/test_tension_length.cpp
    app/test_quick_release.cpp
    app/test_simulate.cpp
    app/test_muscles_commands.cpp
    app/test_muscles_modes.cpp
    app/test_reduced_dynamics.cpp
    app/test_basis_cache.cpp
    app/test_reduction_edges.cpp
    app/test_tight_tolerance.cpp
    app/test_render_command.cpp
    app/test_golden_frames.cpp
    app/test_static_neo_hookean.cpp
    app/test_frog_sag.cpp
    app/test_biceps_flexion.cpp
    app/test_trajectory_cache.cpp
    app/test_exports.cpp
    app/test_contact.cpp
    app/test_human_gastrocnemius.cpp
    app/test_profile.cpp
    app/test_tapered_muscle.cpp
    app/test_modes_command.cpp
    app/test_static_continuation.cpp
    app/test_osmesa_loading.cpp
    app/test_camera_framing.cpp
    app/test_huge_page_relaunch.cpp
    app/test_movie_framing.cpp
    app/test_camera_path.cpp
    app/test_movie_look.cpp
    app/test_progress.cpp
    app/test_cage_command.cpp
    app/test_free_body.cpp
    app/test_bad_inputs.cpp
    app/test_fuzz_findings.cpp
  LIBS myofem_app myofem::io myofem::model myofem::scene myofem::embed myofem::muscle myofem::render myofem::fem myofem::util PNG::PNG
       tomlplusplus::tomlplusplus)
# a library by libOSMesa's SONAME that lacks its entry points, alone in its
# directory, for LD_LIBRARY_PATH in test_osmesa_loading.cpp
add_library(myofem_fake_osmesa SHARED app/fake_osmesa.cpp)
set_target_properties(myofem_fake_osmesa PROPERTIES PREFIX "" OUTPUT_NAME "${MYOFEM_OSMESA_SONAME}" SUFFIX ""
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/fake_osmesa")
# the cage tests write surfaces in every format assimp exports, and share tests/cage's shapes
find_package(assimp REQUIRED)
target_link_libraries(test_app PRIVATE assimp::assimp)
target_include_directories(test_app PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_app PRIVATE MYOFEM_BINARY_DIR="${PROJECT_BINARY_DIR}/tests"
  MYOFEM_OSMESA_SONAME="${MYOFEM_OSMESA_SONAME}"
  MYOFEM_FAKE_OSMESA_DIR="$<TARGET_FILE_DIR:myofem_fake_osmesa>")
add_dependencies(test_app myofem myofem_fake_osmesa)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/test_ccx_agreement.cpp)
  target_sources(test_app PRIVATE app/test_ccx_agreement.cpp)
endif()

# numerical stability sweeps through the real command (ctest -L stress)
add_executable(test_stress app/test_stress.cpp)
target_link_libraries(test_stress PRIVATE GTest::gtest_main myofem::warnings)
target_compile_definitions(test_stress PRIVATE
  MYOFEM_EXECUTABLE="$<TARGET_FILE:myofem>" MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_stress myofem)
gtest_discover_tests(test_stress DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${MYOFEM_TEST_TIMEOUT} LABELS stress)

# the Slurm farm scripts on a throwaway one-node cluster (skips, exit 77, where
# slurm-wlm or munge cannot start); its own limits stay below TIMEOUT so that
# it always gets to stop the daemons
add_test(NAME farm.slurm_clip
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/farm/test_slurm_farm.sh $<TARGET_FILE:myofem> ${PROJECT_SOURCE_DIR})
set_tests_properties(farm.slurm_clip PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 LABELS "farm;slurm")

myofem_add_test_binary(test_cage
  SOURCES
    cage/test_cage_builder.cpp
    cage/test_winding_number.cpp
    cage/test_surface_repair.cpp
    cage/test_curve_geometry.cpp
    cage/test_sections.cpp
    cage/test_lattice.cpp
    cage/test_cage_outputs.cpp
  LIBS myofem::cage myofem::scene myofem::embed myofem::fem)
target_include_directories(test_cage PRIVATE ${PROJECT_SOURCE_DIR})

# the source tree's structure (issue #15): what each src/ folder may include,
# and no source file over 600 lines; --self-test: both checks catch a breach
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(check layering length)
  add_test(NAME structure.${check}
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/structure/check_structure.py ${PROJECT_SOURCE_DIR} ${check})
endforeach()
add_test(NAME structure.self_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/structure/check_structure.py --self-test)
