add_executable(odyn_bench_eq7 bench_eq7.cpp)
target_link_libraries(odyn_bench_eq7 PRIVATE odyn odyn_warnings benchmark::benchmark)

add_executable(odyn_work_precision work_precision.cpp)
target_link_libraries(odyn_work_precision PRIVATE odyn odyn_warnings)
