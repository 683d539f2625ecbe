#pragma once
// The subcommands of the `lcmsph` program; main.cpp only parses the command line.
#include <string>
#include <vector>

#include "case/case.hpp"

namespace lcmsph::app {

struct RunArguments {
  std::string case_file;
  std::string out_dir;  // empty: runs/<case name>
  std::vector<std::string> overrides;
  int threads = 0;      // 0: OpenMP's default
  bool plot = false;    // draw the figures (lcmsph plot) once the run has ended
  std::string resume_dir;  // continue the interrupted run in this output directory
  bool overwrite = false;  // replace the results of another case in the output directory
  bool force = false;      // run a case whose estimated cost is beyond this machine
};

struct CompareArguments {
  std::vector<std::string> run_dirs;
  std::string figure_dir;
  std::string labels;   // comma-separated, one per run; empty: the directory names
  double depth = 0.0;   // m; 0: the plotting tool's default
};

int run_command(const RunArguments& args);
// Figures of one run into figure_dir (empty: OUT_DIR/figures), and overlays of several runs; both run
// tools/lcmsph_plot.py with LCMSPH_PYTHON (default: the interpreter found at configure time).
int plot_command(const std::string& out_dir, const std::string& figure_dir);
int compare_command(const CompareArguments& args);
int python_tool(const std::vector<std::string>& arguments);
// `seeding_dir`: where a 3D part's seeding goes for ParaView ("" for nowhere; refused for a 2D case).
int check_command(const std::string& case_file, const std::vector<std::string>& overrides, bool force,
                  const std::string& seeding_dir = "");
// check_command's part for a 3D case (check_part.cpp).
int check_part_command(const Case& c, const std::string& case_file, const std::vector<std::string>& overrides,
                       const std::string& seeding_dir, bool force);

}  // namespace lcmsph::app
