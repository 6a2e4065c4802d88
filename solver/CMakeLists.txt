# The solver: physics only (scene -> simulation -> results). Depends on Eigen, OpenMP and
# nlohmann_json (for scene files); knows nothing of studies, SQLite or HTTP.
add_library(shelter_solver
  scene/json_reader.cpp
  scene/scene_json.cpp
  scene/sha256.cpp
  core/cell_grid.cpp
  core/hull_geometry.cpp
  core/rigid_body.cpp
  core/particles.cpp
  core/float_mirror.cpp
  core/float_passes.cpp
  core/pair_loop_portable.cpp
  core/pair_loop_avx512.cpp
  core/sph_sampling.cpp
  core/line_system.cpp
  core/series_signal.cpp
  core/mooring_layout.cpp
  core/sparse_rows.cpp
  core/free_surface.cpp
  effects/registry.cpp
  effects/effect.cpp
  effects/time_integration_verlet.cpp
  effects/time_integration_isph.cpp
  effects/fluid_maxima.cpp
  effects/pressure_isph.cpp
  effects/isph_body_rows.cpp
  effects/particle_shifting.cpp
  effects/outflow.cpp
  effects/neighbour_grid.cpp
  effects/pressure_wcsph.cpp
  effects/wall_boundary_adami.cpp
  effects/wall_contact.cpp
  effects/shelter_hull.cpp
  effects/body_boundary_adami.cpp
  effects/fluid_body_force.cpp
  effects/body_output.cpp
  effects/rigid_body_6dof.cpp
  effects/body_ground_contact.cpp
  effects/mooring_edem.cpp
  effects/keel_uplift.cpp
  effects/mooring_hydrodynamics.cpp
  effects/front_tracking.cpp
  effects/probes.cpp
  effects/health_check.cpp
  effects/vtk_output.cpp
  io/vtk_writer.cpp
  io/run_output.cpp
  run/scene_builder.cpp
  run/effect_order.cpp
  run/pipeline.cpp
  run/simulation.cpp
)
target_include_directories(shelter_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shelter_solver PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
                      PRIVATE shelter_warnings)

# The AVX-512 build of the pair loop gets the instruction set whatever -march says; it runs only
# where cpu_has_avx512() (core/pair_kernel.h).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(core/pair_loop_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-mfma;-mbmi2")
endif()

# GCC 12's -Wmaybe-uninitialized misfires inside Eigen's AVX-512 packet code that the sparse
# solver instantiates (avx512fintrin.h, '__Y'); the project's own code there is checked by the
# other warnings and by the sanitizer build.
set_source_files_properties(core/sparse_rows.cpp effects/pressure_isph.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized")
