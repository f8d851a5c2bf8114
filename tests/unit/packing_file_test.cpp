// The packing file shared with the peer decks: round trip, and errors that name the line.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "io/packing_file.hpp"

namespace liq::test {
namespace {

TEST(PackingFile, RoundTripIsExact) {
  io::SpherePacking p;
  p.lo = dem::Vec3(0, -1e-3, 0);
  p.hi = dem::Vec3(0.01, 0.02, 0.03);
  p.x = {dem::Vec3(1e-3, 2e-3, 3e-3), dem::Vec3(0.1 / 3, 1.0 / 7, 2.0 / 9)};
  p.r = {1.25e-3, 1.0 / 1234.5};
  const std::string path = ::testing::TempDir() + "packing.txt";
  io::write_packing(path, p);
  const auto q = io::read_packing(path);
  EXPECT_EQ(q.lo, p.lo);
  EXPECT_EQ(q.hi, p.hi);
  ASSERT_EQ(q.r.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(q.x[i], p.x[i]);
    EXPECT_EQ(q.r[i], p.r[i]);
  }
}

TEST(PackingFile, BadLinesNameFileAndLine) {
  const std::string path = ::testing::TempDir() + "bad.txt";
  auto expect = [&](const char* text, const char* fragment) {
    std::ofstream(path) << text;
    try {
      io::read_packing(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect("0 1 0 1\n", "bad.txt:1: header");
  expect("# box\n0 1 0 1 0 1\n0.5 0.5 0.5\n", "bad.txt:3: expected `x y z r`");
  expect("0 1 0 1 0 1\n0.5 0.5 0.5 -1\n", "bad.txt:2: radius");
  expect("0 1 0 1 0 1\n0.5 x 0.5 1\n", "bad.txt:2: not a number");
  expect("1 0 0 1 0 1\n", "xhi > xlo");
}

}  // namespace
}  // namespace liq::test
