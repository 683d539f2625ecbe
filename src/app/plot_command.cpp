// `lcmsph plot` and `lcmsph compare`: the figures are drawn by tools/lcmsph_plot.py (matplotlib); the
// C++ side writes the data and hands over to the script, waiting for it and passing on its exit status.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "app/commands.hpp"

namespace lcmsph::app {

namespace {

std::string setting(const char* environment, const char* built_in) {
  const char* value = std::getenv(environment);
  return value != nullptr && *value != '\0' ? value : built_in;
}

}  // namespace

int python_tool(const std::vector<std::string>& arguments) {
  const std::string python = setting("LCMSPH_PYTHON", LCMSPH_PYTHON);
  const std::string script = setting("LCMSPH_TOOLS_DIR", LCMSPH_TOOLS_DIR) + "/lcmsph_plot.py";
  if (!std::filesystem::is_regular_file(script)) {
    std::fprintf(stderr, "error: plotting script '%s' not found (set LCMSPH_TOOLS_DIR)\n", script.c_str());
    return 2;
  }
  std::vector<std::string> words = {python, script};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t child = fork();
  if (child < 0) {
    std::fprintf(stderr, "error: cannot start '%s': %s\n", python.c_str(), std::strerror(errno));
    return 2;
  }
  if (child == 0) {
    execv(python.c_str(), argv.data());
    std::fprintf(stderr, "error: cannot run '%s' for the figures: %s (install python3-matplotlib, or set "
                 "LCMSPH_PYTHON)\n", python.c_str(), std::strerror(errno));
    _exit(2);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) return 2;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 2;
}

int plot_command(const std::string& out_dir, const std::string& figure_dir) {
  std::vector<std::string> args = {"plot", out_dir};
  if (!figure_dir.empty()) args.insert(args.end(), {"--out", figure_dir});
  return python_tool(args);
}

int compare_command(const CompareArguments& a) {
  std::vector<std::string> args = {"compare"};
  args.insert(args.end(), a.run_dirs.begin(), a.run_dirs.end());
  args.insert(args.end(), {"--out", a.figure_dir});
  if (!a.labels.empty()) args.insert(args.end(), {"--labels", a.labels});
  if (a.depth > 0) args.insert(args.end(), {"--depth", fmt::format("{}", a.depth)});
  return python_tool(args);
}

}  // namespace lcmsph::app
