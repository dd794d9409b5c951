#include "erlangen/io/piecewise_file.hpp"

#include "erlangen/core/error.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace erlangen {
namespace {

TEST(PiecewiseFile, WritesMoreThanOnePieceByteExact) {
  const auto path = test::temp_dir("piecewise_file") / "big.txt";
  std::string expected;
  PiecewiseFile file(path.string());
  std::size_t largest_held = 0;
  for (int i = 0; expected.size() < 3'500'000; ++i) {
    // Every byte value, NUL and newline among them, in lines of varying length.
    std::string line = std::to_string(i) + ':';
    for (int k = 0; k < i % 97; ++k) line += char((i * 31 + k) % 256);
    line += '\n';
    expected += line;
    file.text += line;
    file.flush_when_full();
    largest_held = std::max(largest_held, file.text.size());
  }
  file.close();
  EXPECT_LT(largest_held, std::size_t(1) << 20);  // never more than a piece held
  const std::string written = test::slurp(path);
  ASSERT_EQ(written.size(), expected.size());
  EXPECT_TRUE(written == expected);
}

TEST(PiecewiseFile, ReportsAFileThatCannotBeOpened) {
  const std::string path = (test::temp_dir("piecewise_file_errors") / "no_such_dir" / "a.json").string();
  try {
    PiecewiseFile file(path);
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot write (No such file or directory)");
  }
}

// A write the device refuses (ENOSPC) is reported when the piece is handed over.
TEST(PiecewiseFile, ReportsAFailedWrite) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  PiecewiseFile file("/dev/full");
  file.text.assign(std::size_t(3) << 20, 'x');
  try {
    file.flush_when_full();
    file.close();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/full: cannot write (No space left on device)");
  }
}

}  // namespace
}  // namespace erlangen
