# The optimizer library: study specs, the SQLite study store, sweeps (issue 5) and the NLopt
# design optimisation (issue 6). It depends on the solver, never on HTTP.
add_library(shelter_optimizer
  optimizer_versions.cpp
  grid_axis.cpp
  study_spec.cpp
  study_points.cpp
  sqlite_db.cpp
  store_schema.cpp
  lease_owner.cpp
  lease_keeper.cpp
  scene_resolution.cpp
  series_blob.cpp
  study_store.cpp
  sweep_runner.cpp
  trial_wire.cpp
  study_export.cpp
  optimize_spec.cpp
  nlopt_names.cpp
  design_score.cpp
  optimize_loop.cpp
  evaluation_rounds.cpp
  running_max.cpp
  guarded_run.cpp
  optimize_store.cpp
  simulation_evaluator.cpp
  optimize_study.cpp
  optimize_runner.cpp
  paper_cases.cpp
  paper_trials.cpp
  paper_checks.cpp
  paper_statements.cpp
  paper_report_json.cpp
  martin_moyce_reference.cpp
  richardson.cpp
  accuracy_cost.cpp
  scene_cost.cpp
  cost_model.cpp)
target_include_directories(shelter_optimizer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shelter_optimizer PUBLIC shelter_solver NLopt::nlopt_cxx SQLite::SQLite3
                      PRIVATE shelter_warnings)
