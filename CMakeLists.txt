cmake_minimum_required(VERSION 3.25)
project(shelter VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(SHELTER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHELTER_WERROR "Treat warnings as errors" ON)
option(SHELTER_NATIVE "Optimise for the build machine's CPU (-march=native); the build runs where it is used" ON)

# Warnings for the project's own code (not for dependencies).
add_library(shelter_warnings INTERFACE)
target_compile_options(shelter_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${SHELTER_WERROR}>:-Werror>)
if(SHELTER_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized misfires on Eigen's intrinsics under ASan instrumentation.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SHELTER_NATIVE)
  add_compile_options(-march=native)
endif()

# The packages the project builds with, found once here so set-up installs them all at once.
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(NLopt 2.7 REQUIRED CONFIG
             PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# MPI is optional: with it `mpirun -n N shelter sweep ...` spreads trials over ranks.
option(SHELTER_WITH_MPI "Build the MPI cluster path when MPI is found" ON)
if(SHELTER_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()

# Where the reference data (tests/data) and scenes live, for tests.
set(SHELTER_REFERENCE_DIR "${CMAKE_SOURCE_DIR}/tests/data" CACHE PATH "Reference data (copied into tests/data with their sources)")
set(SHELTER_SCENES_DIR "${CMAKE_SOURCE_DIR}/studies/scenes")

add_subdirectory(solver)
add_subdirectory(optimizer)
add_subdirectory(reports)
add_subdirectory(server)
add_subdirectory(cli)

enable_testing()
add_subdirectory(tests)
