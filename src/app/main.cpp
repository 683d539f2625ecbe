// lcmsph: SPH simulation of liquid composite molding. Command-line entry point.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "app/commands.hpp"

int main(int argc, char** argv) {
  CLI::App cli{"lcmsph: smoothed particle hydrodynamics simulation of resin flow in liquid composite molding"};
  cli.require_subcommand(1);

  lcmsph::app::RunArguments run_args;
  CLI::App* run = cli.add_subcommand("run", "run a case and write its results");
  run->add_option("case", run_args.case_file, "case file (TOML); none with --resume");
  run->add_option("--out", run_args.out_dir, "output directory (default: runs/<case name>)");
  run->add_option("--set", run_args.overrides, "override a case value: KEY=VALUE, e.g. resin.viscosity=0.2")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run->add_option("--threads", run_args.threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 4096));
  run->add_flag("--plot", run_args.plot, "draw the figures into OUT_DIR/figures when the run ends");
  run->add_option("--resume", run_args.resume_dir,
                  "continue the interrupted run in this output directory from its last sound checkpoint");
  run->add_flag("--overwrite", run_args.overwrite,
                "write into an output directory that holds another case's results (its lcmsph files are removed)");
  run->add_flag("--force", run_args.force, "run even when the estimated cost (memory, time) is beyond this machine");

  std::string check_case;
  std::vector<std::string> check_overrides;
  CLI::App* check = cli.add_subcommand("check", "validate a case and print its derived numbers; runs nothing");
  check->add_option("case", check_case, "case file (TOML)")->required();
  check->add_option("--set", check_overrides, "override a case value: KEY=VALUE")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  bool check_force = false;
  check->add_flag("--force", check_force, "report the case even when its estimated cost is beyond this machine");
  std::string check_seeding;
  check->add_option("--write-seeding", check_seeding,
                    "a 3D part: write its seeding (seeding.vtp, surface.vtp) into this directory for ParaView");

  std::string plot_dir, plot_figures;
  CLI::App* plot = cli.add_subcommand("plot", "draw the figures of a run (PNG, into OUT_DIR/figures)");
  plot->add_option("out_dir", plot_dir, "output directory of a run")->required();
  plot->add_option("--out", plot_figures, "figure directory (default: OUT_DIR/figures)");

  lcmsph::app::CompareArguments compare_args;
  CLI::App* compare = cli.add_subcommand("compare", "overlay several runs: gate pressures, wetted fractions, fronts");
  compare->add_option("run_dirs", compare_args.run_dirs, "output directories of runs")->required()->expected(2, 1000);
  compare->add_option("--out", compare_args.figure_dir, "figure directory")->required();
  compare->add_option("--labels", compare_args.labels, "comma-separated labels, one per run");
  compare->add_option("--depth", compare_args.depth, "front depth below the first gate for the front shapes, m")
      ->check(CLI::PositiveNumber);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return cli.exit(e);  // --version and the like
    std::fprintf(stderr, "error: %s (lcmsph --help for usage)\n", e.what());  // one line, exit 2
    return 2;
  }
  if (*run) return lcmsph::app::run_command(run_args);
  if (*check) return lcmsph::app::check_command(check_case, check_overrides, check_force, check_seeding);
  if (*plot) return lcmsph::app::plot_command(plot_dir, plot_figures);
  if (*compare) return lcmsph::app::compare_command(compare_args);
  return 2;
}
