# The HTTP server library: the API over the optimizer's store, the job queue that
# runs studies, and the static web pages. Depends on the optimizer, never on the CLI.
add_library(shelter_server
  server_versions.cpp
  api_error.cpp
  study_kinds.cpp
  job_queue.cpp
  study_service.cpp
  api_views.cpp
  study_best.cpp
  request_params.cpp
  meta_handlers.cpp
  study_handlers.cpp
  trial_handlers.cpp
  worker_handlers.cpp
  http_workers.cpp
  static_files.cpp
  api_routes.cpp
  api_server.cpp)
target_include_directories(shelter_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shelter_server PUBLIC shelter_optimizer PkgConfig::HTTPLIB PRIVATE shelter_warnings)
target_compile_definitions(shelter_server PRIVATE SHELTER_SERVER_VERSION="${PROJECT_VERSION}")
