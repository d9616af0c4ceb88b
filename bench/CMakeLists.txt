# Benchmarks: not tests. Run them with launch_scripts/bench.sh; results are recorded in bench/*.md.
add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE rdh_sim benchmark::benchmark)

add_executable(policy_bench policy_bench.cc bench_main.cc)
target_link_libraries(policy_bench PRIVATE rdh_run benchmark::benchmark)
target_precompile_headers(policy_bench REUSE_FROM rdh_policy)

add_executable(train_bench train_bench.cc bench_main.cc)
target_link_libraries(train_bench PRIVATE rdh_run benchmark::benchmark)
target_compile_definitions(train_bench PRIVATE RDH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_precompile_headers(train_bench REUSE_FROM rdh_policy)

add_executable(bag_bench bag_bench.cc)
target_link_libraries(bag_bench PRIVATE rdh_inspect benchmark::benchmark)
