// The writer's number formatting: the most significant digits that fit the field.
#include <gtest/gtest.h>

#include "hbm/io/keyword/writer.hpp"

namespace hbm::keyword {
namespace {

// A value read from a full 10-column field keeps all its digits when written back: the
// leading zero of a fraction is dropped rather than a digit (DECK B451 impactor
// `.351312696`).
TEST(Writer, DropsTheLeadingZeroToKeepDigits) {
  EXPECT_EQ(format_real(0.351312696, 10), ".351312696");
  EXPECT_EQ(format_real(-0.51234568, 10), "-.51234568");
  EXPECT_EQ(format_real(0.25, 10), "      0.25");
  EXPECT_EQ(format_real(-0.000123456789, 10), "-1.2346e-4");
  EXPECT_EQ(format_real(-29.782769, 10), "-29.782769");
}

// The shortest exponent ("1e20", not "1e+20"), a point after an integer unless it leaves
// no room for a digit, and node coordinates (16 columns) to 14 significant digits.
TEST(Writer, CompactExponentsIntegersAndCoordinates) {
  EXPECT_EQ(format_real(1e20, 10), "      1e20");
  EXPECT_EQ(format_real(-1e-20, 10), "    -1e-20");
  EXPECT_EQ(format_real(1e-5, 8), "    1e-5");
  EXPECT_EQ(format_real(1.5e-4, 10), "   0.00015");
  EXPECT_EQ(format_real(3.0, 10), "        3.");
  EXPECT_EQ(format_real(12345678.0, 8), "12345678");
  EXPECT_EQ(format_real(123456.789, 8), "123456.8");
  EXPECT_EQ(format_real(-2.0 / 3.0, 8), "-.666667");
  EXPECT_EQ(format_real(0.1, 16), "             0.1");
  EXPECT_EQ(format_real(-191.0139320515312, 16), "-191.01393205153");
}

}  // namespace
}  // namespace hbm::keyword
