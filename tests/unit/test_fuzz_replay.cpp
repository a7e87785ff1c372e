// The fuzz targets' checks (tests/fuzz/fuzz_targets.cpp) on the files the studio ships, and on
// every input kept under tests/data/fuzz/TARGET: the crashes libFuzzer found, each a regression
// test once its fault is fixed (scripts/fuzz.sh keeps them there).
#include <doctest/doctest.h>

#include <filesystem>

#include "test_support.hpp"
#include "tests/fuzz/fuzz_targets.hpp"

using namespace sms;

namespace {

void run_on(const char* target, const std::filesystem::path& file) {
  const fuzz::Target* t = fuzz::target_named(target);
  REQUIRE(t);
  CAPTURE(file.string());
  CHECK_NOTHROW(t->run(test::read_file(file)));
}

std::vector<std::filesystem::path> files_in(const std::filesystem::path& dir, const std::string& extension = "") {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(dir)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && (extension.empty() || entry.path().extension() == extension)) files.push_back(entry.path());
  return files;
}

}  // namespace

TEST_CASE("the fuzz targets' round trips hold for the arenas, results and experiments the studio ships") {
  const auto root = test::source_dir();
  int checked = 0;
  for (const auto& f : files_in(root / "assets/missions", ".json")) run_on("arena_json", f), ++checked;
  for (const auto& f : files_in(root / "assets/missions", ".argos")) run_on("argos", f), ++checked;
  for (const auto& f : files_in(root / "docs/results/protocols", ".json")) run_on("demo_cho_result", f), run_on("charts", f), ++checked;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root / "docs/results"))
    if (e.path().filename() == "experiment.json") run_on("experiment", e.path()), run_on("charts", e.path()), ++checked;
  CHECK(checked > 20);
  for (const char* controller : {"--nstates 1 --s0 0 --rwm0 50", "--nstates 2 --s0 4 --att0 3.3 --n0 1 --n0x0 0 --c0x0 3 --p0x0 4 --w0x0 7.5 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.25"})
    CHECK_NOTHROW(fuzz::target_named("fsm_config")->run(controller));
}

TEST_CASE("every fuzz target refuses an input no reader takes without a fault, and the targets are the seven") {
  for (const fuzz::Target& t : fuzz::targets()) CHECK_NOTHROW(t.run("\xff{[<"));
  CHECK(fuzz::targets().size() == 7);
  CHECK_FALSE(fuzz::target_named("nothing"));
}

TEST_CASE("every input libFuzzer found and tests/data/fuzz keeps is read without a fault") {
  const auto kept = test::source_dir() / "tests/data/fuzz";
  int replayed = 0;
  for (const fuzz::Target& t : fuzz::targets())
    for (const auto& f : files_in(kept / t.name)) run_on(t.name, f), ++replayed;
  MESSAGE(replayed << " kept fuzz inputs replayed");
}
