#include <cmath>

#include <gtest/gtest.h>

#include "io/export_fixtures.hpp"
#include "zome/error.hpp"
#include "zome/io/physical.hpp"

using namespace zome;
using namespace zome::io;

namespace {
const double kPhi = (1 + std::sqrt(5.0)) / 2;
}

TEST(Physical, B0IsVZomeBallScaleTimesTwoPhiSquared) {
  // Hand computation: 1 lattice unit = 17.673 mm / 2; b0 = 2φ² units.
  EXPECT_NEAR(kMmPerLatticeUnit, 8.8365, 1e-12);
  EXPECT_NEAR(b0Millimetres(), 2 * kPhi * kPhi * 8.8365, 1e-9);
  EXPECT_NEAR(b0Millimetres(), 46.2685, 1e-3);
}

TEST(Physical, StrutLengthsFollowTheExactRatios) {
  const double b0 = b0Millimetres();
  EXPECT_NEAR(strutMillimetres({Color::Blue, 0}), b0, 1e-9);
  EXPECT_NEAR(strutMillimetres({Color::Blue, 1}), kPhi * b0, 1e-9);
  EXPECT_NEAR(strutMillimetres({Color::Blue, 2}), kPhi * kPhi * b0, 1e-9);
  EXPECT_NEAR(strutMillimetres({Color::Yellow, 0}), std::sqrt(3.0) / 2 * b0, 1e-9);
  EXPECT_NEAR(strutMillimetres({Color::Yellow, 2}), kPhi * kPhi * std::sqrt(3.0) / 2 * b0, 1e-9);
  EXPECT_NEAR(strutMillimetres({Color::Red, 0}), std::sqrt(2 + kPhi) / 2 * b0, 1e-9);
  EXPECT_NEAR(strutMillimetres({Color::Red, 1}), kPhi * std::sqrt(2 + kPhi) / 2 * b0, 1e-9);
  EXPECT_NEAR(strutMillimetres({Color::Yellow, 0}), 40.070, 1e-3);
  EXPECT_NEAR(strutMillimetres({Color::Red, 0}), 44.004, 1e-3);
}

TEST(Physical, ParsesLengthsWithUnits) {
  EXPECT_DOUBLE_EQ(parseLengthMetres("1.4m"), 1.4);
  EXPECT_NEAR(parseLengthMetres("140cm"), 1.4, 1e-12);
  EXPECT_NEAR(parseLengthMetres("1400mm"), 1.4, 1e-12);
  EXPECT_NEAR(parseLengthMetres("55in"), 1.397, 1e-12);
  EXPECT_NEAR(parseLengthMetres(" 55 IN "), 1.397, 1e-12);
  EXPECT_NEAR(parseLengthMetres("2.5e-1m"), 0.25, 1e-12);
}

TEST(Physical, RejectsBadLengthsWithOneLineErrors) {
  for (const char* bad : {"1.4", "", "m", "1.4km", "-1m", "0m", "abcm", "1.4.2m", "infm", "nanm", "1e999m", "1,4m"}) {
    try {
      parseLengthMetres(bad, "--height");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const OptionsError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("--height"), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
}

TEST(Physical, ModelDimensionsAreTheBallCentreBox) {
  ZomeModel m = fixture::gridModel(3, 2);
  m.transform.scale = 7.5;  // world scale does not change the real size
  m.transform.translation = {10, 20, 30};
  const PhysicalSize s = physicalSize(m);
  EXPECT_NEAR(s.widthMm(), 3 * b0Millimetres(), 1e-9);
  EXPECT_NEAR(s.heightMm(), 2 * b0Millimetres(), 1e-9);
  EXPECT_NEAR(s.depthMm(), 0, 1e-12);
  // A quarter turn about +z swaps width and height (the axes are the world's).
  m.transform.rotation << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const PhysicalSize r = physicalSize(m);
  EXPECT_NEAR(r.widthMm(), 2 * b0Millimetres(), 1e-9);
  EXPECT_NEAR(r.heightMm(), 3 * b0Millimetres(), 1e-9);
}

TEST(Physical, B0WorldForPhysicalSize) {
  // A surface 2 world units tall built 1.4 m tall: 1.4 m holds 1.4/0.0462685 b0, so b0 is 2/that.
  EXPECT_NEAR(b0WorldForPhysicalSize(2.0, 1.4), 2.0 * 0.0462685 / 1.4, 1e-6);
  // Consistency: with that b0, the surface extent measured in b0 times the real b0 is the target.
  const double b0w = b0WorldForPhysicalSize(3.7, 0.55);
  EXPECT_NEAR(3.7 / b0w * b0Millimetres() / 1000, 0.55, 1e-12);
  EXPECT_THROW(b0WorldForPhysicalSize(0, 1), OptionsError);
  EXPECT_THROW(b0WorldForPhysicalSize(1, -1), OptionsError);
  EXPECT_THROW(b0WorldForPhysicalSize(NAN, 1), OptionsError);
}

TEST(Physical, FormatsForPeople) {
  EXPECT_EQ(formatMillimetres(46.2685), "46.3 mm");
  EXPECT_EQ(formatMillimetres(463.4), "463 mm");
  EXPECT_EQ(formatMillimetres(1420), "1.42 m");
}

TEST(Physical, PartsScaleMakesTheChosenRealSize) {
  const PhysicalSize size = io::physicalSize(zome::fixture::gridModel(3, 2));  // 3 × 2 B0 squares in z = 0
  const double b0 = io::b0Millimetres();
  ASSERT_NEAR(size.widthMm(), 3 * b0, 1e-9);
  // 1 m wide: every length times 1000 / (3 b0); the height follows by the same factor.
  const double k = io::partsScaleForSize(size, io::SizeAxis::Width, 1.0);
  EXPECT_NEAR(k, 1000.0 / (3 * b0), 1e-12);
  EXPECT_NEAR(k * size.heightMm(), 2000.0 / 3, 1e-9);
  EXPECT_NEAR(io::partsScaleForSize(size, io::SizeAxis::Height, 2 * b0 / 1000.0), 1.0, 1e-12);
  EXPECT_THROW(io::partsScaleForSize(size, io::SizeAxis::Width, 0), zome::OptionsError);
  EXPECT_THROW(io::partsScaleForSize(size, io::SizeAxis::Width, std::nan("")), zome::OptionsError);
  EXPECT_THROW(io::partsScaleForSize(io::PhysicalSize{}, io::SizeAxis::Height, 1.0), zome::OptionsError);
}
