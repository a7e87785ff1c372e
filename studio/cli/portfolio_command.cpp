#include "studio/cli/portfolio_command.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "core/formats/design_json.hpp"
#include "studio/cli/arena_files.hpp"
#include "studio/cli/commands.hpp"
#include "studio/cli/portfolio_report.hpp"

namespace sms::cli {

namespace {

struct PortfolioOptions {
  std::string result;
  int size = 3, realities = 10, runs = 10;
  std::uint64_t seed = 1;
};

void portfolio(const PortfolioOptions& o, int& exit_code) {
  std::string error;
  const auto text = read_text_file(o.result, error);
  if (!text) {
    std::cerr << "studio: " << error << "\n";
    exit_code = kExitIo;
    return;
  }
  const auto file = read_demo_cho_json(*text, error);
  if (!file) {
    std::cerr << "studio: " << o.result << ": not a Demonstration-Cho result: " << error << "\n";
    exit_code = kExitBadInput;
    return;
  }
  ArenaReadResult arena_read = read_designed_arena(*text);
  if (!arena_read.arena) {
    std::cerr << "studio: " << o.result << ": the result records no arena it was designed on\n";
    exit_code = kExitBadInput;
    return;
  }
  report_portfolio(file->result, *arena_read.arena, {o.size, o.realities, o.runs, o.seed}, o.result, std::cout, exit_code);
}

}  // namespace

void add_portfolio(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("portfolio",
                                 "A Demonstration-Cho result's most different good designs, told apart by their features, each with its "
                                 "score and its drop in pseudo-realities");
  auto o = std::make_shared<PortfolioOptions>();
  cmd->add_option("RESULT", o->result, "A Demonstration-Cho result (studio design --method demo-cho -o)")->required();
  cmd->add_option("--size", o->size, "How many designs (K): the lowest-t design, then each time the one farthest by its features "
                                     "from those picked, among the better half by t")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--realities", o->realities, "Pseudo-realities each design is assessed in")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--runs", o->runs, "Runs in the design model and in each pseudo-reality")->check(CLI::Range(1, 10000))->capture_default_str();
  cmd->add_option("--seed", o->seed, "The runs' first seed; the pseudo-realities are drawn from it too")->capture_default_str();
  cmd->callback([o, &exit_code] { portfolio(*o, exit_code); });
}

}  // namespace sms::cli
