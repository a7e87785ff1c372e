# Drawing with ImGui draw lists, with no GL library of its own: the scene and the charts, the
# fonts, ImGui's triangles on GL 1.x and PNG. Whoever links it brings the GL: OSMesa for the
# off-screen renderer, libGL for the desktop window (never both in one binary).
add_library(sms_scene STATIC
  render/png_codec.cpp
  render/fonts.cpp
  render/text_fit.cpp
  render/draw_data_gl.cpp
  render/scene/arena_drawing.cpp
  render/scene/flow_drawing.cpp
  render/scene/reward_drawing.cpp
  render/charts/plot_frame.cpp
  render/charts/curve_chart.cpp
  render/charts/band_chart.cpp
  render/charts/box_chart.cpp
  render/charts/pfsm_diagram.cpp
  render/charts/pfsm_layout.cpp
)
target_include_directories(sms_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sms_scene PUBLIC sms_core PkgConfig::IMGUI PRIVATE PNG::PNG)

# Off-screen pictures: OSMesa (llvmpipe) renders the scenes; one render thread.
# OSMesa is loaded when the first picture is drawn (render/osmesa_library.cpp), not linked: it
# brings LLVM, which would cost every command about 70 ms of start-up. Only its headers here.
add_library(sms_render STATIC
  render/offscreen_renderer.cpp
  render/osmesa_library.cpp
  render/render_thread.cpp
  render/pictures.cpp
)
target_include_directories(sms_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(sms_render PUBLIC sms_scene PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)

# The server serves docs/openapi.yaml as it was built with it (GET /api/v1/openapi.yaml). The
# text goes in as string literals of whole lines, each under 30,000 bytes: C++ compilers need
# take no literal above 65,536 (-Woverlength-strings), and the description is longer.
file(READ ${PROJECT_SOURCE_DIR}/docs/openapi.yaml sms_openapi_rest)
set(SMS_OPENAPI_PARTS "")
string(LENGTH "${sms_openapi_rest}" sms_openapi_left)
while(sms_openapi_left GREATER 0)
  set(sms_openapi_cut ${sms_openapi_left})
  if(sms_openapi_left GREATER 30000)
    string(SUBSTRING "${sms_openapi_rest}" 0 30000 sms_openapi_piece)
    string(FIND "${sms_openapi_piece}" "\n" sms_openapi_cut REVERSE)
    math(EXPR sms_openapi_cut "${sms_openapi_cut} + 1")
  endif()
  string(SUBSTRING "${sms_openapi_rest}" 0 ${sms_openapi_cut} sms_openapi_piece)
  string(APPEND SMS_OPENAPI_PARTS "    R\"sms_openapi(${sms_openapi_piece})sms_openapi\",\n")
  string(SUBSTRING "${sms_openapi_rest}" ${sms_openapi_cut} -1 sms_openapi_rest)
  string(LENGTH "${sms_openapi_rest}" sms_openapi_left)
endwhile()
configure_file(server/openapi_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/openapi_text.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/openapi.yaml)

# A design's run cache as a file (design --resume, the server's jobs): no database.
add_library(sms_run_files STATIC store/run_cache_store.cpp)
target_include_directories(sms_run_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sms_run_files PUBLIC sms_core)

# The server: SQLite store, REST (cpp-httplib), WebSocket (Boost.Beast) and design jobs.
# A library so the integration tests can use the store directly.
add_library(sms_server STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/openapi_text.cpp
  store/sqlite.cpp
  store/studio_store.cpp
  server/access_policy.cpp
  server/arena_service.cpp
  server/experiment_job.cpp
  server/job_events.cpp
  server/job_manager.cpp
  server/job_runs.cpp
  server/job_settings.cpp
  server/simulate_service.cpp
  server/run_request.cpp
  server/assess_service.cpp
  server/assessment_jobs.cpp
  server/portfolio_view.cpp
  server/ws_hub.cpp
  server/http_api.cpp
  server/picture_service.cpp
  server/studio_server.cpp
  server/launched_design.cpp
)
target_include_directories(sms_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sms_server PUBLIC sms_core sms_run_files sms_render nlohmann_json::nlohmann_json PRIVATE PkgConfig::HTTPLIB PkgConfig::SQLITE3 Boost::headers Threads::Threads)

# The desktop builder's UI (Dear ImGui windows over the core's Arena), shared by the window
# and `studio render-ui`.
add_library(sms_desktop_ui STATIC desktop/builder_ui.cpp desktop/builder_design_panel.cpp desktop/design_runner.cpp desktop/design_views.cpp)
target_include_directories(sms_desktop_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sms_desktop_ui PUBLIC sms_scene)

# The desktop window: GLFW + libGL, so a binary of its own (the studio links OSMesa);
# `studio desktop` runs it. Built when GLFW and OpenGL are installed.
find_package(glfw3 QUIET)
find_package(OpenGL QUIET COMPONENTS OpenGL)
if(glfw3_FOUND AND OpenGL_FOUND)
  add_executable(studio-desktop desktop/desktop_main.cpp desktop/input_script.cpp)
  target_link_libraries(studio-desktop PRIVATE sms_desktop_ui glfw OpenGL::GL CLI11::CLI11)
  target_compile_definitions(studio-desktop PRIVATE SMS_VERSION="${PROJECT_VERSION}")
  set(SMS_HAVE_DESKTOP ON PARENT_SCOPE)
else()
  message(STATUS "GLFW or OpenGL not found: studio-desktop is not built (scripts/setup.sh installs them)")
endif()

add_executable(studio
  main.cpp
  cli/arena_files.cpp
  cli/commands.cpp
  cli/simulate_command.cpp
  cli/simplify_command.cpp
  cli/calibrate_command.cpp
  cli/assess_command.cpp
  cli/portfolio_command.cpp
  cli/portfolio_report.cpp
  cli/controller_choice.cpp
  cli/reality_model_file.cpp
  cli/compressed_text.cpp
  cli/fsm_config_argv.cpp
  cli/demo_cho_checkpoint.cpp
  cli/design_command.cpp
  cli/progress_display.cpp
  cli/run_rate.cpp
  cli/design_report.cpp
  cli/experiment_command.cpp
  cli/experiment_assessment.cpp
  cli/resume_mismatch.cpp
  cli/experiment_report.cpp
  cli/stop_on_signals.cpp
  cli/render_commands.cpp
  cli/sibling_program.cpp
  cli/evaluator_choice.cpp
)
target_link_libraries(studio PRIVATE sms_core sms_run_files sms_render sms_desktop_ui CLI11::CLI11 ZLIB::ZLIB)

# `studio serve` runs this program in its place (cli/sibling_program.hpp): the server's
# libraries (cpp-httplib with OpenSSL and brotli, SQLite) load for it alone.
add_executable(studio-serve serve_main.cpp cli/serve_command.cpp cli/sibling_program.cpp)
target_link_libraries(studio-serve PRIVATE sms_server CLI11::CLI11 Threads::Threads)
target_compile_definitions(studio-serve PRIVATE SMS_VERSION="${PROJECT_VERSION}")
# The checkout's path in this one file only: in every file's compile line it would make each
# fresh clone (CI makes one) miss ccache for all of them.
set_source_files_properties(cli/serve_command.cpp PROPERTIES COMPILE_DEFINITIONS SMS_WEB_DIR="${PROJECT_SOURCE_DIR}/web")

# One design over many machines (docs/cluster.md): Open MPI, optional. Without it the studio
# is the same but for mpirun.
if(SMS_WITH_MPI)
  # MPI's C interface from C++ (the C++ bindings are deprecated and not used).
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
endif()
# The parts of studio/cluster that need no MPI (messages, the worker's thread pool), tested
# on their own.
add_library(sms_cluster_base STATIC cluster/wire.cpp cluster/worker_pool.cpp)
target_include_directories(sms_cluster_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sms_cluster_base PUBLIC sms_core Threads::Threads)
if(MPI_CXX_FOUND)
  # The MPI library is loaded when mpirun started the process (cluster/mpi_library.cpp), not
  # linked: MPI's headers here, and the runtime name of the library found (libmpi.so.40).
  get_filename_component(SMS_MPI_REAL "${MPI_mpi_LIBRARY}" REALPATH)
  string(REGEX REPLACE "(\\.so\\.[0-9]+)(\\.[0-9]+)*$" "\\1" SMS_MPI_RUNTIME "${SMS_MPI_REAL}")
  add_library(sms_cluster STATIC cluster/mpi_library.cpp cluster/mpi_world.cpp cluster/mpi_protocol.cpp cluster/mpi_evaluator.cpp cluster/mpi_worker.cpp)
  target_include_directories(sms_cluster PUBLIC ${MPI_CXX_INCLUDE_DIRS})
  target_compile_definitions(sms_cluster PUBLIC ${MPI_CXX_COMPILE_DEFINITIONS} PRIVATE SMS_MPI_LIBRARY="${SMS_MPI_RUNTIME}")
  target_link_libraries(sms_cluster PUBLIC sms_cluster_base Threads::Threads PRIVATE ${CMAKE_DL_LIBS})
  target_link_libraries(studio PRIVATE sms_cluster)
  target_compile_definitions(studio PRIVATE SMS_HAVE_MPI)
  set(SMS_HAVE_MPI ON PARENT_SCOPE)
else()
  message(STATUS "MPI not found or SMS_WITH_MPI=OFF: the studio is built without mpirun support")
endif()
target_compile_definitions(studio PRIVATE SMS_VERSION="${PROJECT_VERSION}")
