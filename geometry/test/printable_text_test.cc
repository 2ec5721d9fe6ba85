#include "geometry/printable_text.h"

#include <gtest/gtest.h>

#include <string>

namespace packbot::geometry {
namespace {

TEST(PrintableText, EscapesEveryByteOutsidePrintableAscii) {
  EXPECT_EQ(PrintableText("last read: 'E'"), "last read: 'E'");
  EXPECT_EQ(PrintableText(std::string("a\xff\x01\n\\b", 6)), "a\\xff\\x01\\x0a\\x5cb");
  EXPECT_EQ(PrintableText(std::string(1, '\0')), "\\x00");
}

TEST(PrintableText, CutsLongTexts) {
  EXPECT_EQ(PrintableText(std::string(500, 'x'), 10), "xxxxxxxxxx...");
  EXPECT_EQ(PrintableText("short", 10), "short");
}

}  // namespace
}  // namespace packbot::geometry
