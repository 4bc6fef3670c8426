// Tests for core/base/file_output.hpp: a file is written whole or, on failure, the older file
// stays and nothing half-written is left; every failure names the file.
#include "core/base/file_output.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/base/error.hpp"
#include "tests/core/test_support.hpp"

namespace bitsim::core {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(FileOutput, AtomicWriteReplacesTheFileWhole) {
  const test::TempDir dir;
  const fs::path file = dir.path() / "out.txt";
  write_file_atomically(file.string(), [](std::ostream& out) { out << "first\n"; });
  write_file_atomically(file.string(), [](std::ostream& out) { out << "second\n"; });
  EXPECT_EQ(read_text(file), "second\n");
  EXPECT_FALSE(fs::exists(file.string() + ".partial"));
}

TEST(FileOutput, AFailedWriteLeavesTheOlderFileAndNoPartialOne) {
  const test::TempDir dir;
  const fs::path file = dir.path() / "out.txt";
  write_file_atomically(file.string(), [](std::ostream& out) { out << "older\n"; });
  EXPECT_THROW(write_file_atomically(file.string(),
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("interrupted");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_text(file), "older\n");
  EXPECT_FALSE(fs::exists(file.string() + ".partial"));
}

TEST(FileOutput, AFileThatCannotBeCreatedIsARunErrorNamingIt) {
  const test::TempDir dir;
  const std::string path = (dir.path() / "no_such_folder" / "out.txt").string();
  try {
    write_file(path, [](std::ostream& out) { out << "x"; });
    FAIL();
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot create file", 0), 0u) << e.what();
  }
  EXPECT_THROW(write_file_atomically(path, [](std::ostream& out) { out << "x"; }), RunError);
}

TEST(FileOutput, WrittenFilesAreSyncedAndSpecialFilesNeedNot) {
  // A regular file is synced (fsync) before write_file returns; /dev/null has nothing to sync
  // and is written all the same; a file that is not there cannot be synced, and says so.
  EXPECT_NO_THROW(write_file("/dev/null", [](std::ostream& out) { out << "x"; }));
  const test::TempDir dir;
  const std::string missing = (dir.path() / "missing.txt").string();
  try {
    sync_to_disk(missing);
    FAIL();
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": cannot write file to disk", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace bitsim::core
