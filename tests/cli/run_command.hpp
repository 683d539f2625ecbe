#pragma once
// Helpers of the command-line tests: run the real `lcmsph` binary (LCMSPH_BINARY) through the shell
// and capture its exit status and its output (stdout and stderr together), and a temporary
// directory per test.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lcmsph_cli_test {

struct CommandResult {
  int exit_code;       // the program's exit status; -1 if it did not exit normally (signal, crash)
  std::string output;  // stdout and stderr together, in the order written
};

// `text` quoted for a POSIX shell: one word, whatever it holds.
inline std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

// Runs a shell command line as written, capturing stdout and stderr.
inline CommandResult run_shell(const std::string& line) {
  const std::string command = "(" + line + ") 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed for: " + command};
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// Runs `lcmsph ARGUMENTS` with ARGUMENTS passed to the shell as written (the caller quotes).
inline CommandResult run_lcmsph(const std::string& arguments) {
  return run_shell(shell_quoted(LCMSPH_BINARY) + " " + arguments);
}

// Runs `lcmsph ARGS...`, each argument one shell word.
inline CommandResult run_lcmsph(const std::vector<std::string>& arguments) {
  std::string line;
  for (const std::string& argument : arguments) line += (line.empty() ? "" : " ") + shell_quoted(argument);
  return run_lcmsph(line);
}

// A fresh, empty directory under the system's temporary directory, removed with everything in it
// when the object goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "lcmsph_cli_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The lines of `text`, without their line breaks (a final line break ends the last line, it does
// not start an empty one).
inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

// A CSV file of numbers with a header row.
inline std::vector<std::string> split_csv_row(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (const char c : line) {
    if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  std::size_t column(const std::string& name) const {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  }
};

// strtod reads "nan" and "inf" as the writer prints them.
inline Csv read_csv(const std::filesystem::path& file) {
  Csv csv;
  const std::vector<std::string> lines = split_lines(read_text(file));
  if (lines.empty()) return csv;
  csv.header = split_csv_row(lines.front());
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<double> row;
    for (const std::string& field : split_csv_row(lines[i])) row.push_back(std::strtod(field.c_str(), nullptr));
    csv.rows.push_back(row);
  }
  return csv;
}

}  // namespace lcmsph_cli_test
