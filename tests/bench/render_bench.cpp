// The off-screen renderer's speed: the first frame (OSMesa context, font atlas, llvmpipe's
// shader compilation) and warm 800 x 800 snapshots of AAC with 20 robots, with and without
// PNG encoding, as milliseconds and as ratios to the baseline workload timed here too.
// Goal: a warm snapshot including PNG under 20 ms.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "core/arena/presets.hpp"
#include "studio/render/offscreen_renderer.hpp"
#include "studio/render/pictures.hpp"
#include "studio/render/png_codec.hpp"
#include "tests/bench/baseline_workload.hpp"

using namespace sms;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main() {
  const double base = bench::baseline_ms();
  std::printf("baseline workload: %.1f ms (the unit of the ratios below)\n\n", base);

  Arena aac = *make_preset("aac");
  render::SnapshotOptions options;
  options.demo = 2;  // 20 robots
  const render::DrawFunction draw = render::arena_snapshot(aac, options);

  const auto first_start = Clock::now();
  render::OffscreenRenderer renderer;
  const render::Image first = renderer.render(800, 800, draw);
  const std::string first_png = render::encode_png(first);
  const double first_ms = ms_since(first_start);

  std::vector<double> frame, encode, total;
  std::size_t bytes = 0;
  for (int k = 0; k < 60; ++k) {
    const auto start = Clock::now();
    const render::Image image = renderer.render(800, 800, draw);
    const auto drawn = Clock::now();
    bytes = render::encode_png(image).size();
    frame.push_back(std::chrono::duration<double, std::milli>(drawn - start).count());
    encode.push_back(ms_since(drawn));
    total.push_back(ms_since(start));
  }
  std::printf("first frame (context, fonts, shaders, PNG): %7.1f ms  (%.2f baselines)\n", first_ms, first_ms / base);
  std::printf("warm snapshot 800x800, AAC + 20 robots:\n");
  std::printf("  draw + read back (median of 60):        %7.2f ms  (%.3f baselines)\n", median(frame), median(frame) / base);
  std::printf("  PNG encoding (median):                  %7.2f ms  (%.3f baselines), %zu bytes\n", median(encode), median(encode) / base, bytes);
  std::printf("  total (median):                         %7.2f ms  (%.3f baselines)   goal: under 20 ms\n", median(total), median(total) / base);
  return 0;
}
