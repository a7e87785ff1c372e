# The design core: no network, no GL, no database, no global state.
add_library(sms_core STATIC
  geometry/convex_polygon.cpp
  geometry/oriented_rect.cpp
  geometry/segment.cpp
  arena/arena.cpp
  arena/arena_shape.cpp
  arena/flows.cpp
  arena/moments.cpp
  arena/arena_queries.cpp
  arena/floor_color.cpp arena/mission_settings.cpp
  arena/validation.cpp
  arena/start_region.cpp
  arena/problem.cpp
  arena/presets.cpp
  arena/preset_demonstrations.cpp
  formats/number_text.cpp
  formats/arena_json.cpp
  formats/argos_export.cpp
  formats/argos_import.cpp
  formats/wall_detection.cpp
  control/fsm_config.cpp
  formats/run_json.cpp
  formats/design_json.cpp
  formats/retired_settings_json.cpp
  formats/irace_parameters.cpp
  formats/experiment_files.cpp
  formats/chart_data.cpp
  formats/run_cache_file.cpp
  formats/simplified_pfsm_json.cpp
  missions/catalog.cpp
  missions/objective_factory.cpp
  missions/patch_count_objectives.cpp
  missions/coverage_objectives.cpp
  missions/network_objective.cpp
  missions/foraging_objective.cpp
  control/robot_view.cpp
  control/behaviours.cpp
  control/conditions.cpp
  control/pfsm.cpp
  control/pfsm_simplify.cpp
  control/pfsm_usage.cpp
  control/evostick.cpp
  sim/static_scene.cpp
  sim/floor_map.cpp
  sim/placement.cpp
  sim/robot_grid.cpp
  sim/sensors.cpp
  sim/physics.cpp
  sim/run.cpp
  sim/trip_counter.cpp
  sim/calibration.cpp
  sim/pose_calibration.cpp
  exec/controller_text.cpp
  exec/simulation_target.cpp
  exec/thread_pool_evaluator.cpp
  exec/run_cache.cpp
  exec/pfsm_usage_runs.cpp
  exec/caching_evaluator.cpp
  design/race_elimination.cpp
  design/race_statistics.cpp
  design/parameter_space.cpp
  design/chocolate_grammar.cpp
  design/irace.cpp
  design/objective_design.cpp
  design/min_norm_point.cpp
  design/assignment.cpp
  design/features.cpp
  design/flow_features.cpp
  design/reward_map.cpp
  design/demonstration_cho.cpp
  design/demo_cho_features.cpp
  design/demo_cho_result.cpp
  design/demo_cho_settings.cpp
  design/demo_cho_best.cpp
  design/demo_cho_stop.cpp
  design/retired_settings.cpp
  design/experiment.cpp
  design/held_out.cpp
)
target_include_directories(sms_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sms_core
  PUBLIC Eigen3::Eigen
  PUBLIC Threads::Threads
  PRIVATE box2d::box2d Boost::headers
  PRIVATE nlohmann_json::nlohmann_json pugixml::pugixml)
