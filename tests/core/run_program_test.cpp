#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "process_temp_dir.h"
#include "airground/core/run_program.h"

namespace airground {
namespace {
namespace fs = std::filesystem;

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(RunProgram, RunsInAFolderWhoseNameHasAQuoteAndASpace) {
  const fs::path dir = airground::test::uniqueTempDir("run_program") / "it's a folder";
  fs::create_directories(dir);
  // The argument reaches the program as one word, quote and all; no shell parses it.
  auto status = runProgram({"touch", {"made by 'touch'"}, dir.string(), ""});
  ASSERT_TRUE(status.ok()) << status.error().message;
  EXPECT_EQ(*status, 0);
  EXPECT_TRUE(fs::exists(dir / "made by 'touch'"));
  fs::remove_all(dir.parent_path());
}

TEST(RunProgram, ReturnsTheProgramsExitStatus) {
  auto status = runProgram({"false", {}, "", ""});
  ASSERT_TRUE(status.ok()) << status.error().message;
  EXPECT_NE(*status, 0);
}

TEST(RunProgram, SendsStandardErrorToTheGivenFile) {
  const fs::path dir = airground::test::uniqueTempDir("run_program_stderr");
  fs::create_directories(dir);
  auto status = runProgram({"ls", {"no such file"}, dir.string(), (dir / "err.log").string()});
  ASSERT_TRUE(status.ok()) << status.error().message;
  EXPECT_NE(*status, 0);
  EXPECT_NE(readFile(dir / "err.log").find("no such file"), std::string::npos);
  fs::remove_all(dir);
}

TEST(RunProgram, MissingProgramIsAnErrorNamingIt) {
  auto status = runProgram({"/nonexistent/gnuplot", {"plots.gp"}, "", ""});
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("/nonexistent/gnuplot: cannot run"), std::string::npos)
      << status.error().message;
}

}  // namespace
}  // namespace airground
