# Google Benchmark suites. Performance goals live here, never in timed tests.
find_package(benchmark REQUIRED)
# Configs that name no solver get the conic default, auto, which loads its tiers
# (csdp, sdpa, subspace): a benchmark of such a config depends on all four.
add_executable(gig_bench bench_case1.cpp bench_attack.cpp)
target_link_libraries(gig_bench PRIVATE gig::framework gig_mas gig_jamming_impl
  benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(gig_bench PRIVATE GIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gig_bench gig_csdp gig_sdpa gig_auto gig_subspace gig_concepts gig_mas_connectivity gig_jamming)

add_executable(gig_bench_scale bench_scale.cpp)
target_link_libraries(gig_bench_scale PRIVATE gig::framework gig_mas benchmark::benchmark benchmark::benchmark_main)
add_dependencies(gig_bench_scale gig_csdp gig_sdpa gig_auto gig_subspace gig_concepts gig_mas_connectivity gig_jamming)

# Nonlinear programs (Ipopt): markets best responses, MAS restoration.
if(TARGET gig_ipopt_impl AND TARGET gig_markets_family)
  add_executable(gig_bench_nlp bench_nlp.cpp)
  target_link_libraries(gig_bench_nlp PRIVATE gig::framework gig_mas gig_markets_family
    gig_ipopt_impl benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(gig_bench_nlp PRIVATE GIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(gig_bench_nlp gig_ipopt gig_concepts gig_markets)
endif()
# CSDP against SDPA on scaled N-layer operator programs (docs/performance.md).
add_executable(gig_bench_solvers bench_solvers.cpp)
target_link_libraries(gig_bench_solvers PRIVATE gig::framework gig_mas gig_jamming_impl
  benchmark::benchmark benchmark::benchmark_main)
add_dependencies(gig_bench_solvers gig_csdp gig_sdpa gig_auto gig_subspace gig_concepts gig_mas_connectivity gig_jamming)
# The exact attacker and its eigen-solves at swarm scale (docs/performance.md).
add_executable(gig_bench_spectral bench_spectral.cpp)
target_link_libraries(gig_bench_spectral PRIVATE gig::framework gig_mas gig_jamming_impl
  benchmark::benchmark benchmark::benchmark_main)
add_dependencies(gig_bench_spectral gig_csdp gig_sdpa gig_auto gig_subspace gig_concepts gig_mas_connectivity gig_jamming)
# The robot and cost attackers' searches at swarm scale (docs/performance.md).
add_executable(gig_bench_node_attack bench_node_attack.cpp)
target_link_libraries(gig_bench_node_attack PRIVATE gig_node_attack_impl benchmark::benchmark benchmark::benchmark_main)
# Finite games: equilibrium enumeration and Lemke–Howson (docs/finite.md).
add_executable(gig_bench_finite bench_finite.cpp)
target_link_libraries(gig_bench_finite PRIVATE gig_finite benchmark::benchmark benchmark::benchmark_main)
# gig sweep's own cost per point (docs/performance.md, "Campaigns"); also bench/sweep_bench.sh.
add_executable(gig_bench_sweep bench_sweep.cpp)
target_link_libraries(gig_bench_sweep PRIVATE gig::framework gig_sweep benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(gig_bench_sweep PRIVATE GIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gig_bench_sweep gig_csdp gig_sdpa gig_auto gig_subspace gig_concepts gig_mas_connectivity gig_jamming)
# Prints the seeded scaled instances of bench_scale.cpp as configs for `gig run`.
add_executable(gig_scale_config scale_config_main.cpp)
# random-failures: enumeration and Monte Carlo on case 1 (docs/performance.md).
add_executable(gig_bench_random_failures bench_random_failures.cpp)
target_link_libraries(gig_bench_random_failures PRIVATE gig::framework gig_random_failures_impl
  benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(gig_bench_random_failures PRIVATE GIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gig_bench_random_failures gig_mas_connectivity)
