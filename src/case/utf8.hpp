#pragma once
// TOML text must be UTF-8 (TOML 1.0, "A TOML file must be a valid UTF-8 encoded Unicode document").
// The case reader checks it before the TOML parser sees the text: Debian 12's toml11 reads past the
// end of its buffer on some invalid bytes in a literal string ('\xAE', found by tests/fuzz).
// Internal to src/case.
#include <cstddef>
#include <optional>
#include <string_view>

namespace lcmsph::case_detail {

// Byte offset of the first byte that does not begin a well-formed UTF-8 sequence (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF), or nothing when the whole text is UTF-8.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

}  // namespace lcmsph::case_detail
