# The optimizer library: study specs, the SQLite study store, sweeps and the NLopt
# design optimisation. It depends on the solver, never on HTTP.
add_library(shelter_optimizer
  cost/cost_model.cpp
  cost/scene_cost.cpp
  cost/study_time.cpp
  execution/guarded_run.cpp
  execution/running_max.cpp
  execution/trial_run.cpp
  execution/trial_worker.cpp
  execution/trial_wire.cpp
  optimizer_versions.cpp
  search/answer_verification.cpp
  search/design_score.cpp
  search/evaluation_rounds.cpp
  search/grid_convergence.cpp
  search/nlopt_names.cpp
  search/nlopt_search.cpp
  search/optimize_runner.cpp
  search/scenario_evaluator.cpp
  search/simulation_evaluator.cpp
  search/sweep_runner.cpp
  store/lease_keeper.cpp
  store/lease_owner.cpp
  store/search_trials.cpp
  store/series_blob.cpp
  store/sqlite_db.cpp
  store/calibration_store.cpp
  store/study_calibration.cpp
  store/store_schema.cpp
  store/study_export.cpp
  store/study_store.cpp
  study/grid_axis.cpp
  study/optimize_resolution.cpp
  study/metric_grade.cpp
  study/optimize_spec.cpp
  study/scenario_spec.cpp
  study/scene_presets.cpp
  study/scene_resolution.cpp
  study/study_resolution.cpp
  study/tsunami_calibration.cpp
  study/states.cpp
  study/study_spec.cpp
)
target_include_directories(shelter_optimizer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shelter_optimizer PUBLIC shelter_solver NLopt::nlopt_cxx SQLite::SQLite3
                      PRIVATE shelter_warnings)

# The MPI transport (execution/mpi_job): rank 0's other ranks as remote runners, and the ranks'
# side of the one worker loop. Its MPI code is compiled only when CMake finds MPI; without it,
# MpiJob says there is no job (and warns when an MPI launcher started the program).
add_library(shelter_mpi execution/mpi_job.cpp)
target_link_libraries(shelter_mpi PUBLIC shelter_optimizer PRIVATE shelter_warnings)
if(MPI_CXX_FOUND)
  target_link_libraries(shelter_mpi PRIVATE MPI::MPI_CXX)
  target_compile_definitions(shelter_mpi PRIVATE SHELTER_HAVE_MPI=1)
endif()
