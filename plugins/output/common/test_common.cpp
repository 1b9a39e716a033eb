// Unit tests of the writers' shared helpers.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "ovoid_testing.hpp"

#include "output_common/atomic_file.hpp"
#include "output_common/base64.hpp"
#include "output_common/number_text.hpp"
#include "output_common/output_files.hpp"

namespace out = ovoid::output;
namespace fs = std::filesystem;

using ovoid::testing::read_file;

// RFC 4648 section 10 test vectors: encoding and decoding both ways.
TEST(OutputBase64, MatchesRfc4648Vectors) {
  const std::pair<std::string, std::string> cases[] = {
      {"", ""},         {"f", "Zg=="},         {"fo", "Zm8="},       {"foo", "Zm9v"},
      {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="}, {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : cases) {
    EXPECT_EQ(out::base64_encode(plain.data(), plain.size()), coded) << plain;
    const auto back = out::base64_decode(coded);
    EXPECT_EQ(std::string(back.begin(), back.end()), plain) << coded;
  }
}

// Every length 0..64 (all three tail cases) and every byte value round-trip.
TEST(OutputBase64, RoundTripsArbitraryBytes) {
  std::mt19937 rng(7);
  for (std::size_t n = 0; n <= 64; ++n) {
    std::vector<unsigned char> bytes(n);
    for (auto& b : bytes) b = static_cast<unsigned char>(rng() & 0xff);
    const std::string text = out::base64_encode(bytes.data(), n);
    EXPECT_EQ(text.size(), 4 * ((n + 2) / 3));
    EXPECT_EQ(out::base64_decode(text), bytes) << "n = " << n;
  }
  std::vector<unsigned char> all(256);
  for (int i = 0; i < 256; ++i) all[i] = static_cast<unsigned char>(i);
  EXPECT_EQ(out::base64_decode(out::base64_encode(all.data(), all.size())), all);
}

TEST(OutputBase64, SkipsWhitespaceAndRefusesMalformedText) {
  const auto v = out::base64_decode("  Zm9v\n YmFy \n");
  EXPECT_EQ(std::string(v.begin(), v.end()), "foobar");
  EXPECT_THROW(out::base64_decode("Zm9"), std::invalid_argument);       // truncated
  EXPECT_THROW(out::base64_decode("Zm*v"), std::invalid_argument);      // bad character
  EXPECT_THROW(out::base64_decode("Zg==Zm9v"), std::invalid_argument);  // data after padding
  EXPECT_THROW(out::base64_decode("Z==="), std::invalid_argument);      // over-padded
}

// The target holds exactly the new text and no temporary file is left behind,
// also when an older file is replaced.
TEST(OutputAtomicFile, ReplacesContentAndLeavesNoTemporary) {
  const std::string d = ovoid::testing::temp_dir("ovoid-atomic");
  const std::string path = d + "/a.pvd";
  out::replace_file_atomically(path, "first version, longer than the second");
  EXPECT_EQ(read_file(path), "first version, longer than the second");
  out::replace_file_atomically(path, "second");
  EXPECT_EQ(read_file(path), "second");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
}

TEST(OutputAtomicFile, MissingFolderIsARunErrorNamingThePath) {
  try {
    out::replace_file_atomically("/nonexistent-ovoid-folder/x.csv", "x");
    FAIL() << "no error";
  } catch (const ovoid::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-ovoid-folder/x.csv.tmp"), std::string::npos);
  }
}

// Shortest text that reads back to the same double; integers stay integers.
TEST(OutputNumberText, RoundTripsDoublesExactly) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 1e-7, 0.0}) {
    const std::string s = out::number_text(v);
    EXPECT_EQ(std::stod(s), v) << s;
  }
  EXPECT_EQ(out::number_text(0.1), "0.1");
  std::string s;
  out::append_number(s, std::uint64_t{18446744073709551615ull});
  EXPECT_EQ(s, "18446744073709551615");
}

TEST(OutputFiles, PrefixIsAFileNamePartOnly) {
  EXPECT_NO_THROW(out::check_prefix(""));
  EXPECT_NO_THROW(out::check_prefix("case-1_run.a"));
  EXPECT_THROW(out::check_prefix("sub/dir"), std::invalid_argument);
  EXPECT_THROW(out::check_prefix(".."), std::invalid_argument);
  EXPECT_THROW(out::check_prefix("a b"), std::invalid_argument);
}

TEST(OutputFiles, StepFileNamesArePaddedToNineDigits) {
  EXPECT_EQ(out::step_file_name("", "particles", 42, "vtp"), "particles_000000042.vtp");
  EXPECT_EQ(out::step_file_name("c1_", "cells", 1234567890ull, "vti"), "c1_cells_1234567890.vti");
  EXPECT_EQ(out::in_folder("/tmp/run", "x.csv"), "/tmp/run/x.csv");
  EXPECT_EQ(out::in_folder("/tmp/run/", "x.csv"), "/tmp/run/x.csv");
  ovoid::PluginContext ctx;
  EXPECT_THROW(out::output_folder(ctx, "vtk"), std::invalid_argument);
}
