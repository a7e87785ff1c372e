#pragma once
// The studio's colours, shared by every picture and the desktop window (ImGui's ABGR packing).
#include <imgui.h>

namespace sms::render::palette {

constexpr ImU32 rgb(int r, int g, int b, int a = 255) { return IM_COL32(r, g, b, a); }

inline constexpr ImU32 kBackground = rgb(255, 255, 255);
inline constexpr ImU32 kFloorGray = rgb(160, 160, 160);
inline constexpr ImU32 kFloorBlack = rgb(16, 16, 16);
inline constexpr ImU32 kFloorWhite = rgb(250, 250, 250);
inline constexpr ImU32 kWall = rgb(52, 62, 80);
inline constexpr ImU32 kObstacle = rgb(132, 94, 60);
inline constexpr ImU32 kSpawnLine = rgb(30, 140, 70);
inline constexpr ImU32 kSpawnFill = rgb(30, 140, 70, 50);
inline constexpr ImU32 kLight = rgb(255, 200, 30);
inline constexpr ImU32 kLightRim = rgb(170, 120, 0);
inline constexpr ImU32 kRobot = rgb(220, 60, 40);
inline constexpr ImU32 kRobotRim = rgb(90, 20, 10);
inline constexpr ImU32 kText = rgb(30, 30, 30);
inline constexpr ImU32 kTextMuted = rgb(100, 100, 100);
inline constexpr ImU32 kGrid = rgb(225, 225, 225);
inline constexpr ImU32 kAxis = rgb(60, 60, 60);

// Distinct colours for curves and methods (Okabe-Ito, readable by colour-blind readers).
inline constexpr ImU32 kSeries[] = {rgb(0, 114, 178), rgb(230, 159, 0), rgb(0, 158, 115), rgb(204, 121, 167),
                                    rgb(86, 180, 233), rgb(213, 94, 0),  rgb(240, 228, 66), rgb(0, 0, 0)};
inline ImU32 series(std::size_t k) { return kSeries[k % (sizeof kSeries / sizeof kSeries[0])]; }

}  // namespace sms::render::palette
