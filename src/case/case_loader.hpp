#pragma once
// Reading a case file: TOML text -> validated lcmsph::Case.
//
// Every problem is reported as one CaseError whose message is a single line
//   FILE:LINE: key 'dotted.key': what is wrong
// (":LINE" is left out when no line is known, e.g. a key missing from a table that is missing too;
// values given by a --set override are reported as "--set KEY=VALUE: key ...").
// Entries of [[gate]] / [[vent]] are named "gate.NAME" once they have a valid name (the form --set
// uses), "gate[N]" before that; holes and points are numbered from 1: "mold.hole[2]", "mold.outline[3]".
#include <stdexcept>
#include <string>
#include <vector>

#include "case/case.hpp"

namespace lcmsph {

struct CaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads the case file at `path`, applies the --set overrides in order (each "dotted.key=VALUE",
// e.g. "resin.viscosity=0.2", "gate.inlet.velocity=0.1", "capillary.pressure=auto"), validates
// everything and returns the case. Throws CaseError.
Case load_case(const std::string& path, const std::vector<std::string>& overrides = {});

// The text of the case file at `path`; throws CaseError when it cannot be read.
std::string read_case_file(const std::string& path);

// The same for TOML text already in memory; `name` stands for the file name in messages and
// becomes Case::source_path.
Case load_case_from_string(const std::string& text, const std::string& name,
                           const std::vector<std::string>& overrides = {});

}  // namespace lcmsph
