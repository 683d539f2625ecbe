#pragma once
// ParaView output: one VTK XML PolyData (.vtp) file per frame, plus a .pvd collection that lists the
// frames with their simulated times.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sph/particles.hpp"

namespace lcmsph {

// Writes every particle (resin, wall and inlet alike) as a vertex cell at (x, y, z) with the point
// arrays velocity (3 components; z 0 in 2D), pressure, density, mass (Float64), kind (UInt8: 0 resin,
// 1 wall, 2 inlet) and tag (Int32), and the simulated time as FieldData "TimeValue".
// Arrays are inline base64 "binary" (UInt64 headers, little endian); the file is written atomically.
// `pressure_datum` is added to the particles' (solver) pressures, so that the file holds the pressure
// relative to ambient.
// Throws std::invalid_argument if the particle arrays differ in length, std::runtime_error on I/O errors.
void write_vtp(const std::filesystem::path& file, const Particles& particles, double time,
               double pressure_datum = 0.0);

// A ParaView .pvd time collection. The file is rewritten (atomically) on construction, as an empty
// collection, and after every add(), so it is valid at any moment of a run, including after a crash.
class PvdCollection {
 public:
  // Replaces any existing file at `pvd_file`. Throws std::runtime_error if it cannot be written.
  explicit PvdCollection(std::filesystem::path pvd_file);

  // Appends a frame. `relative_vtp_path` is stored as given and is resolved by ParaView relative to
  // the .pvd file's directory.
  void add(double time, const std::string& relative_vtp_path);

  // For checkpoints: the frames so far, and putting them back (the file is rewritten).
  const std::vector<std::pair<double, std::string>>& frames() const { return frames_; }
  void restore_frames(std::vector<std::pair<double, std::string>> frames) {
    frames_ = std::move(frames);
    rewrite();
  }

 private:
  void rewrite() const;

  std::filesystem::path pvd_file_;
  std::vector<std::pair<double, std::string>> frames_;  // (time, relative path), in order added
};

}  // namespace lcmsph
