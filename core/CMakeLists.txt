# The design core: no network, no GL, no database, no global state.
add_library(sms_core STATIC
  geometry/convex_polygon.cpp
  geometry/oriented_rect.cpp
  geometry/segment.cpp
  arena/arena.cpp
  arena/arena_shape.cpp
  arena/arena_queries.cpp
  arena/floor_color.cpp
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
  formats/fsm_config.cpp
  missions/catalog.cpp
)
target_include_directories(sms_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sms_core
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json pugixml::pugixml)
