find_package(benchmark REQUIRED)

# hybridcat_add_benchmark(<name> <sources...>)
function(hybridcat_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hybridcat::hybridcat benchmark::benchmark_main)
  hybridcat_set_warnings(${name})
endfunction()

hybridcat_add_benchmark(learner_benchmark knowledge/learner_benchmark.cpp)
hybridcat_add_benchmark(sort_benchmark eval/sort_benchmark.cpp)
hybridcat_add_benchmark(perception_benchmark vision/perception_benchmark.cpp)
hybridcat_add_benchmark(store_benchmark io/store_benchmark.cpp)
