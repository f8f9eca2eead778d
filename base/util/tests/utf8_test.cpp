#include "jl2p/util/utf8.hpp"

#include <gtest/gtest.h>

#include "jl2p/util/error.hpp"

namespace jl2p {
namespace {

TEST(Utf8, DecodesValidTextAndNamesTheFirstBadByte) {
  EXPECT_EQ(decode_utf8("a\xC3\xA9\xE2\x82\xAC", "t").size(), 3u);  // a, e acute, euro sign
  for (const char* bad : {"ab\xFF", "ab\xC0\xAF", "ab\xED\xA0\x80", "ab\xE2\x82"}) {
    try {
      check_utf8(bad, "--label");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "--label: byte 2 is not valid UTF-8 text");
    }
  }
}

// What a file held, quoted in an error, cannot move the cursor, change colours or break the
// line: control bytes and invalid bytes print as \xNN, text stays text.
TEST(Utf8, PrintableEscapesControlAndInvalidBytes) {
  EXPECT_EQ(printable("joint \x1b[31mred\x1b[0m\nnext\r\t\x7f"),
            "joint \\x1b[31mred\\x1b[0m\\x0anext\\x0d\\x09\\x7f");
  EXPECT_EQ(printable("caf\xC3\xA9 \xFF\xC3"), "caf\xC3\xA9 \\xff\\xc3");
  EXPECT_EQ(printable("plain text, 12.5 Hz"), "plain text, 12.5 Hz");
}

}  // namespace
}  // namespace jl2p
