// Checkpoints and resume (issue 5): a run killed at random moments (SIGKILL, so nothing of it gets to
// clean up), or stopped by SIGINT / SIGTERM, and resumed each time with `lcmsph run --resume`, ends
// with the same timeseries.csv, fill_time.csv and particles.pvd, byte for byte, as one that was never
// interrupted; a torn newest checkpoint is detected by its checksum and the previous one used.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "run_command.hpp"
#include "solvers/linear_solver.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using lcmsph_cli_test::read_text;
using lcmsph_cli_test::run_lcmsph;
using lcmsph_cli_test::TempDir;

// Starts `lcmsph ARGS` with its output appended to `log`; returns its pid.
pid_t spawn_lcmsph(const std::vector<std::string>& arguments, const fs::path& log) {
  std::vector<std::string> words = {LCMSPH_BINARY};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return failed == 0 ? pid : -1;
}

std::vector<fs::path> checkpoints(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::exists(dir / "checkpoints"))
    for (const auto& entry : fs::directory_iterator(dir / "checkpoints"))
      if (entry.path().extension() == ".ckpt") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The step of the newest checkpoint in `dir`, -1 when there is none.
long long newest_step(const fs::path& dir) {
  const std::vector<fs::path> files = checkpoints(dir);
  if (files.empty()) return -1;
  const std::string name = files.back().filename().string();  // step_000001234.ckpt
  return std::stoll(name.substr(5, name.size() - 10));
}

// Lets the process run until it has written a checkpoint newer than `after_step`, then `extra`
// seconds more (or until its next checkpoint, if sooner), and sends it `signal_number`; or waits for it to end when `signal_number` is 0.
// Returns its exit status, or -signal if a signal ended it.
int run_until_checkpoint(pid_t pid, const fs::path& dir, long long after_step, double extra, int signal_number) {
  int status = 0;
  auto ended = [&] { return waitpid(pid, &status, WNOHANG) == pid; };
  auto result = [&] { return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status); };
  if (signal_number == 0) {
    waitpid(pid, &status, 0);
    return result();
  }
  while (newest_step(dir) <= after_step) {
    if (ended()) return result();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  // At most until the checkpoint after that one: however the machine's speed varies, an attempt
  // moves the run on by less than two checkpoint intervals.
  const long long first_new = newest_step(dir);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(extra);
  while (std::chrono::steady_clock::now() < until && newest_step(dir) == first_new) {
    if (ended()) return result();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, signal_number);
  waitpid(pid, &status, 0);
  return result();
}

nlohmann::json summary_without_clock(const fs::path& dir) {
  nlohmann::json s = nlohmann::json::parse(read_text(dir / "summary.json"));
  for (const char* key : {"wall_s", "particle_steps_per_s", "peak_rss_bytes", "phase_wall_s", "threads", "resumes"}) s.erase(key);
  return s;
}

struct Interruptions {
  int kills = 0, sigints = 0, sigterms = 0, torn = 0;
};

// Runs the case uninterrupted, then again through eight interruptions, each followed by a resume,
// then to its end, and compares. Each interruption comes at a random moment within the checkpoint
// interval after the run has written a new checkpoint (so that every attempt moves the run on by one
// to two intervals, and the eight come before its end whatever the machine's speed): anywhere in a
// step, in an output or in a checkpoint's write. `intervals` is the number of checkpoint intervals
// of the whole run (at least 20).
Interruptions expect_resumed_run_identical(const std::string& case_file, const std::vector<std::string>& settings,
                                           int intervals) {
  TempDir tmp;
  const fs::path reference = tmp.path() / "reference", interrupted = tmp.path() / "interrupted";
  const fs::path log = tmp.path() / "log.txt";
  std::vector<std::string> fresh = {"run", case_file, "--threads", "2"};
  for (const std::string& s : settings) fresh.insert(fresh.end(), {"--set", s});
  std::vector<std::string> first = fresh, again = fresh;
  first.insert(first.end(), {"--out", reference.string()});
  again.insert(again.end(), {"--out", interrupted.string()});
  const auto started = std::chrono::steady_clock::now();
  const auto r = run_lcmsph(first);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const double interval_wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / intervals;

  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> delay(0.0, interval_wall);
  Interruptions seen;
  int status = -1;
  for (int attempt = 0; attempt < 40 && status != 0; ++attempt) {
    const std::vector<std::string> arguments =
        checkpoints(interrupted).empty() ? again
                                         : std::vector<std::string>{"run", "--resume", interrupted.string(), "--threads", "2"};
    const int signal_number = attempt >= 8 ? 0 : attempt == 3 ? SIGINT : attempt == 6 ? SIGTERM : SIGKILL;
    const long long step = newest_step(interrupted);
    const pid_t pid = spawn_lcmsph(arguments, log);
    if (pid <= 0) {
      ADD_FAILURE() << "cannot start lcmsph";
      break;
    }
    status = run_until_checkpoint(pid, interrupted, step, delay(random), signal_number);  // the ninth runs to the end
    if (status == -SIGKILL) {
      ++seen.kills;
      EXPECT_FALSE(fs::exists(interrupted / "timeseries.csv")) << "a killed run left a timeseries.csv";
      EXPECT_FALSE(fs::exists(interrupted / "summary.json")) << "a killed run left a summary.json";
    } else if (status == 130 || status == 143) {
      ++(status == 130 ? seen.sigints : seen.sigterms);
      const nlohmann::json s = nlohmann::json::parse(read_text(interrupted / "summary.json"));
      EXPECT_EQ(s.at("status"), "interrupted");
      EXPECT_TRUE(fs::exists(interrupted / s.at("checkpoint").get<std::string>()));
    } else if (status != 0) {
      ADD_FAILURE() << "unexpected exit status " << status << "\n" << read_text(log);
      break;
    }
    // After the second kill the newest checkpoint is torn in half, as by a power cut mid-write on a
    // file system that does not order its writes.
    const std::vector<fs::path> present = checkpoints(interrupted);
    if (status != 0 && seen.kills >= 2 && seen.torn == 0 && present.size() >= 2) {
      fs::resize_file(present.back(), fs::file_size(present.back()) / 2);
      ++seen.torn;
    }
  }
  EXPECT_EQ(status, 0) << read_text(log);
  const std::string output = read_text(log);
  EXPECT_NE(output.find("torn"), std::string::npos) << output;
  EXPECT_NE(output.find("using the previous checkpoint"), std::string::npos) << output;
  for (const char* file : {"timeseries.csv", "fill_time.csv", "particles.pvd", "sensors.csv"}) {
    if (std::string(file) == "sensors.csv" && !fs::exists(reference / file)) continue;  // a case without sensors
    const std::string expected = read_text(reference / file);
    EXPECT_FALSE(expected.empty()) << file;
    EXPECT_EQ(read_text(interrupted / file), expected) << file << " of the resumed run differs";
  }
  EXPECT_EQ(summary_without_clock(interrupted), summary_without_clock(reference));
  EXPECT_EQ(seen.kills, 6);
  EXPECT_EQ(seen.sigints, 1);
  EXPECT_EQ(seen.sigterms, 1);
  EXPECT_EQ(seen.torn, 1);
  return seen;
}

TEST(Resume, DarcyCase1KilledAndResumedIsBitIdentical) {
  // Case 1 with two sensors, so that sensors.csv and the first-wet times are continued too, and its
  // bottom vent closing when resin reaches it (at about 1.4 s), so that a closed vent's walls are too.
  TempDir cases;
  const fs::path case_file = cases.path() / "case1_sensors.toml";
  std::ofstream(case_file) << read_text(fs::path(LCMSPH_EXAMPLES) / "darcy/case1_single_gate.toml")
                           << "\n[[sensor]]\nname = \"near\"\nat = [0.04, 0.02]\n"
                           << "\n[[sensor]]\nname = \"corner\"\nat = [0.075, 0.004]\n";
  const Interruptions seen = expect_resumed_run_identical(
      case_file.string(), {"simulation.end_time=3.0", "output.checkpoint_interval=0.1", "vent.bottom.close_when=\"arrival\""},
      30);
  std::printf("Darcy case 1: survived %d kill -9, %d SIGINT, %d SIGTERM, %d torn checkpoint\n", seen.kills,
              seen.sigints, seen.sigterms, seen.torn);
}

// The fixed-particle Darcy solver: its operator and neighbour lists are built again on reading, its
// fill fractions and pressures are read; the closing vent rebuilds the operator mid-run.
TEST(Resume, DarcyCvCase1KilledAndResumedIsBitIdentical) {
  const Interruptions seen = expect_resumed_run_identical(
      std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml",
      {"simulation.solver=\"darcy_cv\"", "simulation.end_time=3.0", "output.checkpoint_interval=0.1",
       "vent.bottom.close_when=\"arrival\"", std::string("darcy.linear_solver=") + (lcmsph::amg_available() ? "\"amg\"" : "\"cg\"")},
      30);
  std::printf("darcy_cv case 1: survived %d kill -9, %d SIGINT, %d SIGTERM, %d torn checkpoint\n", seen.kills,
              seen.sigints, seen.sigterms, seen.torn);
}

TEST(Resume, WcsphStripKilledAndResumedIsBitIdentical) {
  const Interruptions seen = expect_resumed_run_identical(
      std::string(LCMSPH_TEST_DATA) + "/strip_short.toml",
      {"simulation.end_time=0.06", "output.checkpoint_interval=0.003", "vent.outlet.close_at=0.03"}, 20);
  std::printf("WCSPH strip: survived %d kill -9, %d SIGINT, %d SIGTERM, %d torn checkpoint\n", seen.kills,
              seen.sigints, seen.sigterms, seen.torn);
}

// A checkpoint of another format version (an older lcmsph's) is refused in one line that names its
// version, with exit status 2, and nothing is continued.
TEST(Resume, RefusesACheckpointOfAnOlderFormatInOneLine) {
  TempDir tmp;
  const fs::path out = tmp.path() / "run";
  const auto first = run_lcmsph({"run", std::string(LCMSPH_EXAMPLES) + "/darcy/case1_single_gate.toml", "--out",
                                 out.string(), "--set", "simulation.end_time=0.2", "--set",
                                 "output.checkpoint_interval=0.05", "--threads", "1"});
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::vector<fs::path> files = checkpoints(out);
  ASSERT_FALSE(files.empty());
  for (const fs::path& file : files) {  // as an older lcmsph would have left them: format version 1
    std::string bytes = read_text(file);
    bytes[8] = 1;  // the version follows the 8-byte magic
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  }
  fs::remove(out / "summary.json");  // an unfinished run, so that --resume looks at the checkpoints
  const std::string series = read_text(out / "timeseries.csv");
  const auto resumed = run_lcmsph({"run", "--resume", out.string()});
  EXPECT_EQ(resumed.exit_code, 2) << resumed.output;
  EXPECT_EQ(std::count(resumed.output.begin(), resumed.output.end(), '\n'), 1) << resumed.output;
  EXPECT_NE(resumed.output.find("checkpoint format version 1, written by an older lcmsph"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(read_text(out / "timeseries.csv"), series) << "the refused resume changed the results";
}

}  // namespace
