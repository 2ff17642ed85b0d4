#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>

#include "process_temp_dir.h"
#include "airground/core/input_file.h"

namespace airground {
namespace {
namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir = airground::test::uniqueTempDir(name);
  fs::create_directories(dir);
  return dir;
}

TEST(InputFile, ReadsARegularFileWhole) {
  const fs::path file = freshDir("input_read") / "a.txt";
  std::ofstream(file) << "line 1\nline 2\n";
  const Result<std::string> content = readInputFile(file.string());
  ASSERT_TRUE(content.ok()) << content.error().message;
  EXPECT_EQ(*content, "line 1\nline 2\n");
}

TEST(InputFile, AMissingFileIsNamed) {
  const std::string path = (freshDir("input_missing") / "nope.yaml").string();
  const Result<std::string> content = readInputFile(path);
  ASSERT_FALSE(content.ok());
  EXPECT_EQ(content.error().message, path + ": no such file");
}

TEST(InputFile, AFolderIsRefusedByName) {
  const fs::path dir = freshDir("input_folder");
  const Result<std::string> content = readInputFile(dir.string());
  ASSERT_FALSE(content.ok());
  EXPECT_EQ(content.error().message, dir.string() + ": is a folder, not a file");
}

TEST(InputFile, ADeviceIsRefusedWithoutReadingIt) {
  // /dev/zero never ends: reading it would hang and grow memory.
  const Result<std::string> content = readInputFile("/dev/zero");
  ASSERT_FALSE(content.ok());
  EXPECT_NE(content.error().message.find("/dev/zero: is not a regular file"), std::string::npos);
}

TEST(InputFile, AFifoIsRefusedWithoutOpeningIt) {
  // Opening a fifo with no writer blocks: the check must come before the open.
  const fs::path fifo = freshDir("input_fifo") / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Status status = checkInputFile(fifo.string());
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("is not a regular file"), std::string::npos);
}

TEST(InputFile, AFileOverTheLimitIsRefusedWithItsSize) {
  const fs::path file = freshDir("input_large") / "big.txt";
  std::ofstream(file) << std::string(101, 'x');
  const Result<std::string> content = readInputFile(file.string(), 100);
  ASSERT_FALSE(content.ok());
  EXPECT_EQ(content.error().message, file.string() + ": 101 bytes, more than the limit of 100");
  EXPECT_TRUE(readInputFile(file.string(), 101).ok());
}

TEST(InputFile, AtomicWriteReplacesTheFileAndLeavesNoTemporary) {
  const fs::path dir = freshDir("input_atomic");
  const fs::path file = dir / "summary.json";
  std::ofstream(file) << "old";
  ASSERT_TRUE(writeFileAtomically(file.string(), "new content").ok());
  EXPECT_EQ(*readInputFile(file.string()), "new content");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(InputFile, AtomicWriteIntoAMissingFolderNamesThePath) {
  const std::string path = (freshDir("input_atomic_missing") / "no" / "summary.json").string();
  const Status status = writeFileAtomically(path, "x");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find(path + ": folder"), std::string::npos);
}

TEST(InputFile, AtomicWriteOverAFolderIsRefused) {
  const fs::path dir = freshDir("input_atomic_folder");
  fs::create_directories(dir / "out.json");
  const Status status = writeFileAtomically((dir / "out.json").string(), "x");
  ASSERT_FALSE(status.ok());
  EXPECT_TRUE(fs::is_directory(dir / "out.json"));
}

}  // namespace
}  // namespace airground
