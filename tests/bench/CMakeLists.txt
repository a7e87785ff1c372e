# Benchmarks: run with scripts/bench.sh (not part of ctest; timing is not a test).
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE sms_core)
add_executable(design_bench design_bench.cpp)
target_link_libraries(design_bench PRIVATE sms_core)
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE sms_render)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR})
