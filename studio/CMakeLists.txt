# Off-screen pictures: OSMesa + ImGui draw lists, PNG. The scene and chart drawing
# (scene/, charts/) only touch ImDrawList, so the desktop window can share it.
add_library(sms_render STATIC
  render/png_codec.cpp
  render/draw_data_gl.cpp
  render/offscreen_renderer.cpp
  render/render_thread.cpp
  render/scene/arena_drawing.cpp
  render/charts/plot_frame.cpp
  render/charts/curve_chart.cpp
  render/charts/box_chart.cpp
  render/charts/pfsm_diagram.cpp
  render/pictures.cpp
)
target_include_directories(sms_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sms_render PUBLIC sms_core PkgConfig::IMGUI PRIVATE PkgConfig::OSMESA PNG::PNG Threads::Threads)

# The server: SQLite store, REST (cpp-httplib), WebSocket (Boost.Beast) and design jobs.
# A library so the integration tests can use the store directly.
add_library(sms_server STATIC
  store/sqlite.cpp
  store/studio_store.cpp
  server/access_policy.cpp
  server/arena_service.cpp
  server/job_manager.cpp
  server/simulate_service.cpp
  server/ws_hub.cpp
  server/http_api.cpp
  server/picture_service.cpp
  server/studio_server.cpp
)
target_include_directories(sms_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sms_server PUBLIC sms_core sms_render nlohmann_json::nlohmann_json PRIVATE PkgConfig::HTTPLIB PkgConfig::SQLITE3 Boost::headers Threads::Threads)

# The desktop builder's UI (Dear ImGui windows over the core's Arena), shared by the window
# and `studio render-ui`.
add_library(sms_desktop_ui STATIC desktop/builder_ui.cpp)
target_include_directories(sms_desktop_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sms_desktop_ui PUBLIC sms_render)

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
  cli/serve_command.cpp
  cli/render_commands.cpp
)
target_link_libraries(studio PRIVATE sms_core sms_server sms_render sms_desktop_ui CLI11::CLI11)
target_compile_definitions(studio PRIVATE SMS_VERSION="${PROJECT_VERSION}" SMS_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
