add_executable(studio
  main.cpp
  cli/arena_files.cpp
  cli/commands.cpp
  cli/simulate_command.cpp
  cli/calibrate_command.cpp
  cli/fsm_config_argv.cpp
  cli/design_command.cpp
  cli/progress_display.cpp
  cli/experiment_command.cpp
)
target_link_libraries(studio PRIVATE sms_core CLI11::CLI11)
target_compile_definitions(studio PRIVATE SMS_VERSION="${PROJECT_VERSION}")
