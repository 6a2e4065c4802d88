# The reports library: judges stored results against the literature and against themselves (the
# seed paper's statements and cases, what accuracy costs, Richardson extrapolation and the grid
# convergence index, reference measurements). Depends on the optimizer's store; used by the CLI
# and the server only. Its headers are included as "reports/NAME.h".
add_library(shelter_reports
  accuracy_cost.cpp
  martin_moyce_reference.cpp
  paper_cases.cpp
  paper_checks.cpp
  paper_report.cpp
  paper_report_json.cpp
  paper_trials.cpp
  richardson.cpp
)
target_include_directories(shelter_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shelter_reports PUBLIC shelter_optimizer PRIVATE shelter_warnings)
