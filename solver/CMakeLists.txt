# The solver: physics only (scene -> simulation -> results). Depends on Eigen, OpenMP and
# nlohmann_json (for scene files); knows nothing of studies, SQLite or HTTP.
add_library(shelter_solver
  scene/hull_geometry.cpp
  scene/json_reader.cpp
  scene/mooring_layout.cpp
  scene/scene_check.cpp
  scene/design_tsunami.cpp
  scene/scene_estimate.cpp
  scene/scene_fields.cpp
  scene/scene_overrides.cpp
  scene/scene_value_fields.cpp
  scene/scene_read.cpp
  scene/scene_write.cpp
  scene/sha256.cpp
  core/bicgstab_float.cpp
  core/coarse_space.cpp
  core/bicgstab_sgs.cpp
  core/candidate_scan.cpp
  core/cell_grid.cpp
  core/float_mirror.cpp
  core/float_passes.cpp
  core/free_surface.cpp
  core/line_system.cpp
  core/pair_loop_avx512.cpp
  core/pair_list.cpp
  core/pair_loop_portable.cpp
  core/pair_loop_simd.cpp
  core/particles.cpp
  core/rigid_body.cpp
  core/series_signal.cpp
  core/sustained_peak.cpp
  core/sparse_rows.cpp
  core/sph_sampling.cpp
  effects/body/body_boundary_adami.cpp
  effects/body/body_ground_contact.cpp
  effects/body/body_output.cpp
  effects/body/design_code_loads.cpp
  effects/body/fluid_body_force.cpp
  effects/body/keel_uplift.cpp
  effects/body/rigid_body_6dof.cpp
  effects/body/shelter_hull.cpp
  effects/checks/health_check.cpp
  effects/effect.cpp
  effects/fluid/fluid_maxima.cpp
  effects/fluid/neighbour_grid.cpp
  effects/fluid/outflow.cpp
  effects/fluid/particle_shifting.cpp
  effects/isph/isph_body_rows.cpp
  effects/isph/pressure_isph.cpp
  effects/isph/time_integration_isph.cpp
  effects/mooring/mooring_edem.cpp
  effects/mooring/mooring_hydrodynamics.cpp
  effects/output/front_tracking.cpp
  effects/output/probes.cpp
  effects/output/vtk_output.cpp
  effects/output/vtk_writer.cpp
  effects/walls/wall_boundary_adami.cpp
  effects/walls/wall_contact.cpp
  effects/wcsph/pressure_wcsph.cpp
  effects/wcsph/time_integration_verlet.cpp
  run/effect_order.cpp
  run/effect_registry.cpp
  run/estimate.cpp
  run/peak_filter.cpp
  run/pipeline.cpp
  run/scene_builder.cpp
  run/simulation.cpp
  run/prototype_metrics.cpp
  io/run_output.cpp
)
target_include_directories(shelter_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shelter_solver PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
                      PRIVATE shelter_warnings PkgConfig::HWY)

# The AVX-512 build of the pair loop gets the instruction set whatever -march says; it runs only
# where cpu_has_avx512() (core/pair_kernel.h).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(core/pair_loop_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-mfma;-mbmi2")
endif()

# The one SIMD source (Google Highway) is compiled from the plain x86-64 baseline, not -march=native:
# each of its copies (AVX-512, AVX2) then gets exactly its own instruction set, so the AVX2 copy
# is the one an AVX2-only CPU runs, and both can be measured on one machine.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(core/pair_loop_simd.cpp PROPERTIES
    COMPILE_OPTIONS "-march=x86-64;-mtune=native")
endif()

# GCC 12's -Wmaybe-uninitialized misfires inside Eigen's AVX-512 packet code that the sparse
# solver instantiates (avx512fintrin.h, '__Y'); the project's own code there is checked by the
# other warnings and by the sanitizer build.
set_source_files_properties(core/sparse_rows.cpp core/bicgstab_float.cpp core/bicgstab_sgs.cpp
  core/coarse_space.cpp effects/isph/pressure_isph.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized")

# The neighbour lists' F(r) and the concentration gradient's weights are each one loop of square
# roots over a row of pairs; without errno to set, GCC vectorises it (the roots are IEEE's either
# way, so the bits do not change). Nothing in these files reads errno.
set_property(SOURCE core/pair_list.cpp core/free_surface.cpp
  APPEND PROPERTY COMPILE_OPTIONS "-fno-math-errno")
