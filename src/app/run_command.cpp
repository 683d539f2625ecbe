#include <omp.h>

#include <csignal>
#include <filesystem>
#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/load_validated_case.hpp"
#include "solvers/run_simulation.hpp"

namespace lcmsph::app {

namespace {
std::atomic<bool> interrupted{false};  // the only process-wide state: a signal handler needs it
extern "C" void on_interrupt(int) { interrupted.store(true); }
}  // namespace

int run_command(const RunArguments& args) {
  const std::optional<Case> c = load_validated_case(args.case_file, args.overrides);
  if (!c) return 2;
  if (args.threads > 0) omp_set_num_threads(args.threads);
  const std::filesystem::path out =
      args.out_dir.empty() ? std::filesystem::path("runs") / std::filesystem::path(args.case_file).stem()
                           : std::filesystem::path(args.out_dir);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  try {
    RunOptions options;
    options.out_dir = out;
    options.interrupt = &interrupted;
    const RunOutcome outcome = run_simulation(*c, options);
    fmt::print("results: {}\n", std::filesystem::absolute(out).string());
    if (args.plot && outcome.exit_code != 130) {
      const int plotted = plot_command(out.string(), "");
      if (plotted != 0) fmt::print(stderr, "error: the run ended but its figures could not be drawn\n");
      if (outcome.exit_code == 0) return plotted;
    }
    return outcome.exit_code;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
}

}  // namespace lcmsph::app
