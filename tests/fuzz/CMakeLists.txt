# libFuzzer targets (clang, -DSMS_FUZZ=ON; scripts/fuzz.sh and scripts/run-tests.sh build them in
# build-fuzz/): one executable per reader and one for the REST API, each test running it for
# SMS_FUZZ_SECONDS from the seed corpus tests/fuzz/seeds.sh gathers.
set(SMS_FUZZ_SECONDS 30 CACHE STRING "How long each fuzz.TARGET test fuzzes")
add_library(sms_fuzz_targets OBJECT fuzz_targets.cpp)
target_include_directories(sms_fuzz_targets PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sms_fuzz_targets PRIVATE sms_core)
foreach(target arena_json argos fsm_config weights demo_cho_result experiment charts)
  add_executable(fuzz_${target} fuzz_main.cpp $<TARGET_OBJECTS:sms_fuzz_targets>)
  target_compile_definitions(fuzz_${target} PRIVATE SMS_FUZZ_TARGET="${target}")
  target_link_libraries(fuzz_${target} PRIVATE sms_core)
endforeach()
# The REST API in process (rest_target.hpp): the server's libraries, built here with the
# sanitizers as well.
add_executable(fuzz_rest rest_main.cpp rest_target.cpp)
target_link_libraries(fuzz_rest PRIVATE sms_server nlohmann_json::nlohmann_json)
foreach(target arena_json argos fsm_config weights demo_cho_result experiment charts rest)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${target}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_target.sh $<TARGET_FILE:fuzz_${target}> ${target} ${SMS_FUZZ_SECONDS}
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus)
  set_tests_properties(fuzz.${target} PROPERTIES TIMEOUT 600)
endforeach()
