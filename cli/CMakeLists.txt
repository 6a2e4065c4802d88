# The `shelter` program: thin subcommands over the libraries.
add_executable(shelter main.cpp cmd_run.cpp cmd_presets.cpp cmd_sweep.cpp cmd_studies.cpp cmd_serve.cpp
                       cmd_optimize.cpp optimize_report.cpp progress_bar.cpp scene_files.cpp
                       cmd_report.cpp accuracy_cost_report.cpp cost_display.cpp calibration_report.cpp study_table.cpp sweep_plan.cpp
                       cmd_worker.cpp token_file.cpp yeh_petroff_report.cpp)
target_link_libraries(shelter PRIVATE shelter_server shelter_reports shelter_mpi CLI11::CLI11 shelter_warnings)
target_compile_definitions(shelter PRIVATE SHELTER_DEFAULT_SCENES_DIR="${SHELTER_SCENES_DIR}"
                                           SHELTER_DEFAULT_WEB_DIR="${CMAKE_SOURCE_DIR}/web"
                                           SHELTER_DEFAULT_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/tests/data"
                                           SHELTER_VERSION="${PROJECT_VERSION}")
