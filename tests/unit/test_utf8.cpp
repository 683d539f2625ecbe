// The case reader's UTF-8 check (src/case/utf8.hpp), which keeps bytes that toml11 misreads away from
// it (tests/fuzz found a heap over-read on "'\xAE'"), and the one-line error a user gets for them.
#include <gtest/gtest.h>

#include <string>

#include "case/case_loader.hpp"
#include "case/utf8.hpp"

namespace {

using lcmsph::case_detail::first_invalid_utf8;

TEST(Utf8, AcceptsWellFormedText) {
  EXPECT_FALSE(first_invalid_utf8(""));
  EXPECT_FALSE(first_invalid_utf8("viscosity = 0.1  # Pa s"));
  EXPECT_FALSE(first_invalid_utf8("name = \"\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80\""));  // é € and an emoji
  EXPECT_FALSE(first_invalid_utf8("\xED\x9F\xBF\xF4\x8F\xBF\xBF"));  // U+D7FF, U+10FFFF: the edges
}

TEST(Utf8, FindsTheFirstBadByte) {
  EXPECT_EQ(first_invalid_utf8("'\xAE'"), 1u);                 // a lone continuation byte
  EXPECT_EQ(first_invalid_utf8("ab\xC3"), 2u);                 // truncated sequence
  EXPECT_EQ(first_invalid_utf8("\xC0\xAF"), 0u);               // overlong '/'
  EXPECT_EQ(first_invalid_utf8("x\xE0\x80\xAF"), 1u);          // overlong 3-byte form
  EXPECT_EQ(first_invalid_utf8("\xED\xA0\x80"), 0u);           // a surrogate, U+D800
  EXPECT_EQ(first_invalid_utf8("ok\xF4\x90\x80\x80"), 2u);     // above U+10FFFF
  EXPECT_EQ(first_invalid_utf8("\xE2\x82\xAC\xFF"), 3u);       // after a good euro sign
}

TEST(Utf8, CaseReaderNamesTheFileLineAndColumn) {
  try {
    lcmsph::load_case_from_string("[resin]\nviscosity = 0.1\nname = '\xAE'\n", "bad.toml");
    FAIL() << "accepted a file that is not UTF-8";
  } catch (const lcmsph::CaseError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.toml:3: not UTF-8: byte 0xAE at column 9 (a TOML file must be UTF-8)");
  }
}

}  // namespace
