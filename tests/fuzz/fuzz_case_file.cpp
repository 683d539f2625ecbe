// libFuzzer target (issue 5): arbitrary bytes as a case file, through the TOML parser, the case
// validation and the geometry checks, as `lcmsph check` and `lcmsph run` read them. Input that is
// not a valid case must end in an exception, which the command line turns into its one-line error
// (CaseError, or another std::exception for what the validation did not foresee); a crash, a hang,
// a leak or a sanitizer report is a failure. Built with clang by scripts/fuzz.sh, seeded with the
// shipped examples and the malformed cases of tests/data/bad.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "case/case_loader.hpp"
#include "geometry/mold.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const lcmsph::Case c = lcmsph::load_case_from_string(text, "fuzz.toml");
    (void)lcmsph::check_geometry(c.mold, c.gates, c.vents, c.sph.spacing);
  } catch (const std::exception&) {
    // the clean error path
  }
  return 0;
}
