# Tests by label: unit (seconds), validation (physics against reference data), integration
# (the CLI as a user runs it), stability (hard cases and the fuzzer), browser (the web page in chromium). `make test` runs every label.
include(GoogleTest)

set(SHELTER_TEST_DEFS SHELTER_REFERENCE_DIR="${SHELTER_REFERENCE_DIR}"
                      SHELTER_SCENES_DIR="${SHELTER_SCENES_DIR}"
                      SHELTER_BINARY="$<TARGET_FILE:shelter>"
                      SHELTER_BINARY_DIR="${CMAKE_BINARY_DIR}")

function(shelter_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE shelter_solver GTest::gtest_main shelter_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
  target_compile_definitions(${name} PRIVATE ${SHELTER_TEST_DEFS})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

shelter_test(unit_tests unit
  unit/kernel_test.cpp
  unit/cell_grid_test.cpp
  unit/eos_dt_test.cpp
  unit/scene_test.cpp
  unit/scene_fields_test.cpp
  unit/pipeline_test.cpp
  unit/effect_order_test.cpp
  unit/effect_order_made_up_test.cpp
  unit/isph_test.cpp
  unit/ppe_tolerance_test.cpp
  unit/isph_fast_path_test.cpp
  unit/bicgstab_sgs_test.cpp
  unit/coarse_space_test.cpp
  unit/sha256_test.cpp
  unit/hull_geometry_test.cpp
  unit/rigid_body_test.cpp
  unit/line_system_test.cpp
  unit/pair_loop_test.cpp
  unit/hull_load_test.cpp
  unit/particle_shifting_test.cpp
  unit/density_gradient_test.cpp
  unit/hull_boundary_test.cpp
  unit/series_signal_test.cpp
  unit/sustained_peak_test.cpp
  unit/design_code_loads_test.cpp
  unit/prototype_metrics_test.cpp
  unit/mooring_safety_test.cpp
  unit/design_tsunami_test.cpp)
# GCC 12's -Wmaybe-uninitialized misfires inside Eigen's AVX-512 packet code (avx512fintrin.h,
# '__Y') where a test takes a norm of a dynamic vector, on machines with AVX-512 only.
set_source_files_properties(unit/isph_fast_path_test.cpp unit/bicgstab_sgs_test.cpp
  unit/coarse_space_test.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-maybe-uninitialized")

shelter_test(validation_tests validation
  validation/hydrostatic_test.cpp
  validation/dambreak_test.cpp
  validation/conservation_test.cpp
  validation/shelter_test.cpp
  validation/free_shelter_test.cpp
  validation/mooring_lines_test.cpp
  validation/mooring_test.cpp
  validation/precision_test.cpp
  validation/wall_impact_test.cpp)

# The hard cases: scenes that break naive solvers, each with the outcome it must
# reach (docs/hard-cases.md).
shelter_test(stability_tests stability
  stability/hard_cases_test.cpp
  stability/fuzz_test.cpp
  fuzz/scene_fuzz.cpp)

# The scene fuzzer: `scripts/fuzz --count N --seed S`.
add_executable(shelter_fuzz fuzz/fuzz_main.cpp fuzz/scene_fuzz.cpp)
target_link_libraries(shelter_fuzz PRIVATE shelter_solver shelter_warnings)
target_include_directories(shelter_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
target_compile_definitions(stability_tests PRIVATE
                           SHELTER_HARD_CASES_DIR="${CMAKE_SOURCE_DIR}/studies/hard_cases")

shelter_test(integration_tests integration
  integration/cli_run_test.cpp)
add_dependencies(integration_tests shelter)

add_subdirectory(bench)

# The optimizer's tests: the same harness, linked with the optimizer and SQLite.
function(shelter_optimizer_test name label)
  shelter_test(${name} ${label} ${ARGN})
  target_link_libraries(${name} PRIVATE shelter_optimizer SQLite::SQLite3)
endfunction()

shelter_optimizer_test(optimizer_unit_tests unit
  unit/optimizer_study_test.cpp
  unit/trial_wire_test.cpp
  unit/optimize_loop_test.cpp
  unit/answer_verification_test.cpp
  unit/tsunami_calibration_test.cpp
  unit/scenario_evaluator_test.cpp
  unit/running_max_test.cpp
  support/cli_store_support.cpp)

# The reports' tests: Richardson/GCI, the accuracy-cost analysis, the seed study files.
shelter_optimizer_test(reports_unit_tests unit
  unit/accuracy_cost_test.cpp
  unit/paper_study_files_test.cpp
  unit/yeh_petroff_test.cpp
  support/paper_store_fixture.cpp)
target_link_libraries(reports_unit_tests PRIVATE shelter_reports)

# The server's worker pool without HTTP, also under the sanitizers. Its one source
# file is compiled in, so the sanitizer build does not build the whole server library.
shelter_optimizer_test(server_unit_tests unit
  unit/http_workers_test.cpp
  ${CMAKE_SOURCE_DIR}/server/http_workers.cpp)
target_include_directories(server_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/server)

shelter_optimizer_test(sweep_integration_tests integration
  integration/study_store_test.cpp
  integration/store_writer_test.cpp
  integration/lease_model_test.cpp
  integration/sweep_remote_test.cpp
  integration/sweep_cli_test.cpp
  support/store_fixtures.cpp
  support/cli_store_support.cpp)
add_dependencies(sweep_integration_tests shelter)

shelter_optimizer_test(optimize_integration_tests integration
  integration/optimize_cli_test.cpp
  support/cli_store_support.cpp)
add_dependencies(optimize_integration_tests shelter)

# The paper report: `shelter report paper` on stores written from the real seed
# study files with hand-chosen metrics (no simulation).
shelter_optimizer_test(paper_report_integration_tests integration
  integration/paper_report_cli_test.cpp
  support/paper_store_fixture.cpp
  support/cli_store_support.cpp)
target_link_libraries(paper_report_integration_tests PRIVATE shelter_reports)
add_dependencies(paper_report_integration_tests shelter)

# What accuracy costs: a small accuracy-cost study swept and reported by the CLI.
shelter_optimizer_test(accuracy_cost_integration_tests integration
  integration/accuracy_cost_cli_test.cpp
  support/cli_store_support.cpp)
add_dependencies(accuracy_cost_integration_tests shelter)
# It runs scripts/plot_accuracy_cost from the source tree.
target_compile_definitions(accuracy_cost_integration_tests PRIVATE
                           SHELTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The HTTP server: the real `shelter serve` on a 127.0.0.1 port, a real client.
# The real server with a named test double around the optimisation evaluator.
add_executable(shelter_throwing_serve support/throwing_evaluator_serve.cpp)
target_link_libraries(shelter_throwing_serve PRIVATE shelter_server shelter_warnings)
target_compile_definitions(shelter_throwing_serve PRIVATE
                           SHELTER_SCENES_DIR="${SHELTER_SCENES_DIR}"
                           SHELTER_SOURCE_WEB_DIR="${CMAKE_SOURCE_DIR}/web")

shelter_optimizer_test(server_integration_tests integration
  integration/server_harness.cpp
  integration/server_api_test.cpp
  integration/server_refusals_test.cpp
  integration/server_truth_test.cpp
  integration/server_leases_test.cpp
  integration/server_workers_test.cpp
  support/cli_store_support.cpp)
target_link_libraries(server_integration_tests PRIVATE PkgConfig::HTTPLIB)
target_compile_definitions(server_integration_tests PRIVATE
                           SHELTER_THROWING_SERVE="$<TARGET_FILE:shelter_throwing_serve>")
add_dependencies(server_integration_tests shelter shelter_throwing_serve)

# The README's HTTP command block, run as written against a real server.
add_test(NAME ReadmeHttpCommandsRunAsWritten
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/readme_http_test.sh
                 ${CMAKE_SOURCE_DIR}/README.md $<TARGET_FILE:shelter> ${CMAKE_SOURCE_DIR})
set_tests_properties(ReadmeHttpCommandsRunAsWritten PROPERTIES LABELS integration TIMEOUT 300)

# `make demo`'s script run for real: a 2-trial study through DEMO_STUDY into a
# temporary store, the table, then again serving on a free loopback port with the trials reused.
add_test(NAME DemoRunsThenServes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/demo_test.sh
                 $<TARGET_FILE:shelter> ${CMAKE_SOURCE_DIR})
set_tests_properties(DemoRunsThenServes PROPERTIES LABELS integration TIMEOUT 300)

# `mpirun -n 3 shelter sweep` and `shelter optimize` for real: every trial once, and
# a killed rank's trial run again. Registered when the build has MPI and mpirun is on the machine.
find_program(SHELTER_MPIRUN mpirun)
if(MPI_CXX_FOUND AND SHELTER_MPIRUN)
  add_test(NAME MpiSweepRanksShareTheTrials
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/mpi_sweep_test.sh
                   $<TARGET_FILE:shelter> ${SHELTER_MPIRUN})
  set_tests_properties(MpiSweepRanksShareTheTrials PROPERTIES LABELS integration TIMEOUT 300)
  add_test(NAME MpiOptimizeRanksRunTheCombinationsSideBySide
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/integration/mpi_optimize_test.sh
                   $<TARGET_FILE:shelter> ${SHELTER_MPIRUN})
  set_tests_properties(MpiOptimizeRanksRunTheCombinationsSideBySide
                       PROPERTIES LABELS integration TIMEOUT 300)
endif()

# The web page in a real browser: Debian's chromium driven by playwright-core from
# web/node_modules (scripts/setup installs both) against the real server.
find_program(SHELTER_NODE node)
if(SHELTER_NODE)
  add_test(NAME BrowserPages
           COMMAND ${SHELTER_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/browser_test.mjs
                   $<TARGET_FILE:shelter> ${CMAKE_SOURCE_DIR}/web ${CMAKE_BINARY_DIR}/browser)
  set_tests_properties(BrowserPages PROPERTIES LABELS browser TIMEOUT 600)
else()
  message(WARNING "node not found: the browser tests are not registered (scripts/setup installs Node.js packages with the machine's npm)")
endif()
