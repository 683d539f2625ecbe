#include <omp.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <memory>
#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/load_validated_case.hpp"
#include "app/output_directory.hpp"
#include "case/case_key_source.hpp"
#include "checkpoint/checkpoint_file.hpp"
#include "common/state_stream.hpp"
#include "common/output_error.hpp"
#include "solvers/run_part.hpp"
#include "solvers/run_simulation.hpp"

namespace lcmsph::app {

namespace {

std::atomic<int> received_signal{0};  // the only process-wide state: a signal handler needs it
static_assert(std::atomic<int>::is_always_lock_free);
extern "C" void on_interrupt(int signal_number) { received_signal.store(signal_number); }

// SIGINT and SIGTERM end the run at the end of the current step, with a checkpoint; the handler is
// reset by the first one (SA_RESETHAND), so a second Ctrl-C stops the program at once. SIGXFSZ (a
// file-size limit) is ignored so that the write fails with EFBIG and is reported like a full disk.
void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  std::signal(SIGXFSZ, SIG_IGN);
}

int refuse(const std::string& message) {
  fmt::print(stderr, "error: {}\n", message);
  return 2;
}

// The case and the checkpoint a resume continues from; nullopt (after a message) when there is none.
struct Resume {
  Case c;
  CheckpointDirectory::Found checkpoint;
};
std::optional<Resume> find_resume(const std::filesystem::path& dir) {
  const std::filesystem::path case_file = dir / "case.toml";
  if (!std::filesystem::exists(case_file)) {
    refuse(fmt::format("--resume {}: no case.toml there (not the output directory of an lcmsph run)", dir.string()));
    return std::nullopt;
  }
  const std::string status = run_status(dir);
  if (!status.empty() && status != "interrupted") {
    refuse(fmt::format("--resume {}: nothing to resume, the run ended (status \"{}\")", dir.string(), status));
    return std::nullopt;
  }
  std::optional<Case> c = load_validated_case(case_file.string(), {});
  if (!c) return std::nullopt;
  std::vector<std::string> notes;
  std::optional<CheckpointDirectory::Found> found = CheckpointDirectory(dir / "checkpoints").newest_sound(notes);
  for (const std::string& note : notes) fmt::print(stderr, "warning: {}\n", note);
  if (!found) {
    refuse(fmt::format("--resume {}: no sound checkpoint in {}", dir.string(), (dir / "checkpoints").string()));
    return std::nullopt;
  }
  return Resume{std::move(*c), std::move(*found)};
}

// A 3D part's solver, its file read, checked and seeded; null (after a one-line message naming the key)
// when the part or the case cannot run.
std::unique_ptr<DarcyPartSolver> make_part_solver(const Case& c, const RunArguments& args) {
  auto fail = [&](const std::string& key, const std::string& message) {
    fmt::print(stderr, "error: {}\n",
               case_key_error(read_case_file(args.case_file), args.case_file, args.overrides, key, message).what());
    return nullptr;
  };
  if (c.air.models_trapped_air())
    fmt::print(stderr, "warning: {}: a 3D part's trapped air is not modelled yet: its dry spots fill as if vented "
                       "(as air.trapped = \"escapes\")\n", args.case_file);
  try {
    SurfaceMesh surface = read_part_surface(c.mold, c.sph.spacing);
    bool refused = false;
    costly_part_check(c, surface, gate_areas(c, surface), args.case_file, args.overrides, "", args.force,
                      refused);  // before seeding it
    if (refused) return nullptr;
    return std::make_unique<DarcyPartSolver>(c, seed_part(c.mold, std::move(surface), c.sph.spacing));
  } catch (const PartError& e) {
    return fail(e.key, e.what());
  }
}

}  // namespace

int run_command(const RunArguments& args) {
  const bool resuming = !args.resume_dir.empty();
  if (resuming && !args.case_file.empty()) return refuse("--resume takes the case from OUT_DIR/case.toml: give no case file");
  if (resuming && (!args.overrides.empty() || !args.out_dir.empty()))
    return refuse("--resume continues the case as it was run: --set and --out cannot be used with it");
  if (!resuming && args.case_file.empty()) return refuse("run: give a case file, or --resume OUT_DIR");
  if (args.threads > 0) omp_set_num_threads(args.threads);

  std::optional<Case> c;
  std::unique_ptr<DarcyPartSolver> part;  // a 3D part's solver, its part read and seeded
  std::optional<Resume> resume;
  std::optional<DirectoryLock> lock;
  std::filesystem::path out;
  RunOptions options;
  auto lock_output = [&]() -> bool {
    lock.emplace(out);
    if (!lock->held())
      refuse(fmt::format("{}: another lcmsph run is writing there (it holds the directory's lock)", out.string()));
    return lock->held();
  };
  try {
    if (resuming) {
      out = args.resume_dir;
      if (!std::filesystem::is_directory(out))
        return refuse(fmt::format("--resume {}: no such directory", out.string()));
      if (!lock_output()) return 2;
      resume = find_resume(out);
      if (!resume) return 2;
      fmt::print(stderr, "resuming from {}\n", resume->checkpoint.file.string());
      options.resume_payload = std::move(resume->checkpoint.payload);
      options.resumed_from = resume->checkpoint.file;
      std::filesystem::remove(out / "summary.json");  // absent while the run goes on
    } else {
      c = load_validated_case(args.case_file, args.overrides);
      if (!c) return 2;
      if (c->simulation.dimension == 3) {
        part = make_part_solver(*c, args);
        if (!part) return 2;
      }
      out = args.out_dir.empty() ? std::filesystem::path("runs") / std::filesystem::path(args.case_file).stem()
                                 : std::filesystem::path(args.out_dir);
      bool refused = false;
      if (!part) costly_case_check(*c, args.case_file, args.overrides, out.string(), args.force, refused);
      if (refused) return 2;
      if (std::filesystem::exists(out) && !std::filesystem::is_directory(out))
        return refuse(fmt::format("--out {}: exists and is not a directory", out.string()));
      if (!lock_output()) return 2;
      if (const auto refusal = refuse_output_directory(out, c->toml_text, args.overwrite)) return refuse(*refusal);
    }
    const Case& run_case = resuming ? resume->c : *c;
    install_signal_handlers();
    options.out_dir = out;
    options.interrupt = &received_signal;
    const RunOutcome outcome = part ? run_part_simulation(run_case, *part, options) : run_simulation(run_case, options);
    fmt::print("results: {}\n", std::filesystem::absolute(out).string());
    const bool interrupted = outcome.summary.status == RunStatus::interrupted;
    if (args.plot && !interrupted) {
      const int plotted = plot_command(out.string(), "");
      if (plotted != 0) fmt::print(stderr, "error: the run ended but its figures could not be drawn\n");
      if (outcome.exit_code == 0) return plotted;
    }
    return outcome.exit_code;
  } catch (const OutputError& e) {
    fmt::print(stderr, "error: {} (results in {} are incomplete)\n", e.what(), out.string());
    return 4;
  } catch (const std::filesystem::filesystem_error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 4;
  } catch (const CheckpointError& e) {
    fmt::print(stderr, "error: --resume {}: {}\n", out.string(), e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
}

}  // namespace lcmsph::app
