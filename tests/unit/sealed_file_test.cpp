// The seal of a stored file (io/sealed_file.hpp): it holds for the file as written and fails,
// with its reason, for each way a file goes bad: cut short, extended, one bit flipped anywhere
// after the seal, stored under another id, or never sealed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/sealed_file.hpp"

namespace liq::test {
namespace {
namespace fs = std::filesystem;

std::string sealed(const std::string& name, const std::string& id) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream f(p, std::ios::binary);
  f << std::string(io::kSealBytes, '\0');
  for (int k = 0; k < 5000; ++k) f << char(k * 7 + 3);
  f.close();
  io::seal_file(p.string(), id);
  return p.string();
}

void flip(const std::string& path, std::size_t offset) {
  std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
  f.seekg(std::streamoff(offset));
  char c = 0;
  f.get(c);
  f.seekp(std::streamoff(offset));
  f.put(char(c ^ 1));
}

TEST(SealedFile, HoldsAsWrittenAndFailsForEachDamage) {
  const std::string p = sealed("liq_seal_ok", "00ff00ff00ff00ff");
  EXPECT_EQ(io::seal_problem(p, "00ff00ff00ff00ff"), "");
  EXPECT_NE(io::seal_problem(p, "1111111111111111").find("sealed as replica 00ff00ff00ff00ff"),
            std::string::npos);
  for (std::size_t offset : {io::kSealBytes, io::kSealBytes + 2500, io::kSealBytes + 4999}) {
    const std::string q = sealed("liq_seal_flip", "ab");
    flip(q, offset);
    EXPECT_NE(io::seal_problem(q, "ab").find("does not match its checksum"), std::string::npos)
        << "offset " << offset;
  }
  const std::string cut = sealed("liq_seal_cut", "ab");
  fs::resize_file(cut, fs::file_size(cut) - 1);
  EXPECT_NE(io::seal_problem(cut, "ab").find("cut short"), std::string::npos);
  const std::string longer = sealed("liq_seal_long", "ab");
  std::ofstream(longer, std::ios::binary | std::ios::app) << "x";
  EXPECT_NE(io::seal_problem(longer, "ab").find("extended"), std::string::npos);
  const fs::path plain = fs::temp_directory_path() / "liq_seal_plain";
  std::ofstream(plain, std::ios::binary) << "\x89HDF\r\n\x1a\n";
  EXPECT_EQ(io::seal_problem(plain.string(), "ab"), "unsealed");
  EXPECT_NE(io::seal_problem("/nonexistent/file.h5", "ab").find("/nonexistent/file.h5"),
            std::string::npos);
}

}  // namespace
}  // namespace liq::test
