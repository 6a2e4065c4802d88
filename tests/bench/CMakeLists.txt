# Benchmarks: built by set-up, run by scripts/bench (they measure; they never pass or fail).
add_executable(bench_wcsph_step bench_wcsph_step.cpp)
target_link_libraries(bench_wcsph_step PRIVATE shelter_solver benchmark::benchmark shelter_warnings)
target_compile_definitions(bench_wcsph_step PRIVATE SHELTER_SCENES_DIR="${SHELTER_SCENES_DIR}")

add_executable(bench_mooring_substep bench_mooring_substep.cpp)
target_link_libraries(bench_mooring_substep PRIVATE shelter_solver benchmark::benchmark shelter_warnings)

# The coordinator's work per trial: a result off the wire, claim + finish in SQLite.
add_executable(bench_store_trial bench_store_trial.cpp)
target_link_libraries(bench_store_trial PRIVATE shelter_optimizer benchmark::benchmark shelter_warnings)

# The ISPH Poisson solve, the single-precision BiCGSTAB against Eigen's, on the same systems.
add_executable(bench_ppe_solve bench_ppe_solve.cpp)
target_link_libraries(bench_ppe_solve PRIVATE shelter_solver shelter_warnings)
target_compile_definitions(bench_ppe_solve PRIVATE SHELTER_SCENES_DIR="${SHELTER_SCENES_DIR}")
# GCC 12's -Wmaybe-uninitialized misfires inside Eigen's AVX-512 packet code (avx512fintrin.h).
target_compile_options(bench_ppe_solve PRIVATE -Wno-maybe-uninitialized)

# The lists' neighbour search: the candidate test a vector at a time against the scalar one, and
# the fluid list from both sides against each pair once.
add_executable(bench_pair_list bench_pair_list.cpp)
target_link_libraries(bench_pair_list PRIVATE shelter_solver shelter_warnings)
