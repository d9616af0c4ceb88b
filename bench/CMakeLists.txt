# Benchmarks: not tests. Run them with launch_scripts/bench.sh; results are recorded in bench/*.md.
add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE rdh_sim benchmark::benchmark)
