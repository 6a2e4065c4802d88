# The reports library: judges stored results against the literature and against themselves (the
# seed paper's statements and cases, what accuracy costs, Richardson extrapolation with the
# observed order, the Martin & Moyce measurements). It reads the optimizer's store; only the
# front ends (the CLI) link it, and the optimizer and the solver never include it, so what judges
# the results stays apart from what produces them. Its headers are included as "reports/NAME.h".
add_library(shelter_reports
  accuracy_cost.cpp
  martin_moyce_reference.cpp
  paper_cases.cpp
  paper_checks.cpp
  paper_report.cpp
  paper_report_json.cpp
  paper_trials.cpp
  yeh_petroff.cpp
)
target_include_directories(shelter_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shelter_reports PUBLIC shelter_optimizer PRIVATE shelter_warnings)
