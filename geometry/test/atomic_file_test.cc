#include "geometry/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace packbot::geometry {
namespace {

std::string Dir(const std::string& name) {
  const std::string dir = std::string(std::getenv("TEST_TMPDIR")) + "/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int FilesIn(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

std::string Message(const std::string& path) {
  try {
    WriteFileAtomically(path, "x", "plan");
  } catch (const FileWriteError& e) {
    return e.what();
  }
  return "no error";
}

TEST(AtomicFile, WritesAndReplacesLeavingNoTemporary) {
  const std::string dir = Dir("replace");
  const std::string path = dir + "/plan.json";
  WriteFileAtomically(path, "first");
  EXPECT_EQ(Read(path), "first");
  WriteFileAtomically(path, std::string("second\0binary", 13));
  EXPECT_EQ(Read(path), std::string("second\0binary", 13));
  WriteFileAtomically(path, "");
  EXPECT_EQ(Read(path), "");
  EXPECT_EQ(FilesIn(dir), 1);
}

TEST(AtomicFile, KeepsPermissionsAndWritesThroughSymlinks) {
  const std::string dir = Dir("keep");
  const std::string path = dir + "/report.json";
  WriteFileAtomically(path, "old");
  ASSERT_EQ(chmod(path.c_str(), 0640), 0);
  WriteFileAtomically(path, "new");
  struct stat st {};
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  const std::string link = dir + "/latest.json";
  std::filesystem::create_symlink(path, link);
  WriteFileAtomically(link, "through the link");
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(Read(path), "through the link");
  EXPECT_EQ(FilesIn(dir), 2);
}

TEST(AtomicFile, FailsWithAMessageAndLeavesNothing) {
  const std::string dir = Dir("fail");
  const std::string missing = Message(dir + "/no/such/dir/plan.json");
  EXPECT_NE(missing.find("cannot write plan '" + dir + "/no/such/dir/plan.json'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("does the directory exist?"), std::string::npos) << missing;
  const std::string directory = Message(dir);
  EXPECT_NE(directory.find("is a directory"), std::string::npos) << directory;
  EXPECT_NE(Message("/proc/packbot_test_plan.json"), "no error");
  EXPECT_NE(Message("").find("no path given"), std::string::npos);
  EXPECT_EQ(FilesIn(dir), 0);
}

// A writer killed mid-write (SIGKILL after the first megabyte of ten) leaves the old file
// as it was: the partial bytes are in a temporary file that never replaced it.
TEST(AtomicFile, AWriterKilledMidWriteLeavesTheOldFileIntact) {
  const std::string dir = Dir("killed");
  const std::string path = dir + "/policy.json";
  WriteFileAtomically(path, "the old, complete policy");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string big(10 << 20, 'n');
    try {
      internal::WriteFileAtomicallyInChunks(path, big, "policy", 64 << 10, [](std::size_t written) {
        if (written >= (1u << 20)) raise(SIGKILL);
      });
    } catch (...) {
      _exit(1);
    }
    _exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  EXPECT_EQ(Read(path), "the old, complete policy");
}

// Two processes writing the same cache file over and over while a third reads it: every
// read is one writer's complete contents.
TEST(AtomicFile, ConcurrentWritersNeverLeaveAMixedFile) {
  const std::string dir = Dir("concurrent");
  const std::string path = dir + "/hulls.cache";
  const std::string a(300000, 'a'), b(200000, 'b');
  WriteFileAtomically(path, a);
  pid_t children[2];
  for (int k = 0; k < 2; ++k) {
    children[k] = fork();
    ASSERT_GE(children[k], 0);
    if (children[k] == 0) {
      try {
        for (int i = 0; i < 40; ++i) WriteFileAtomically(path, k == 0 ? a : b);
      } catch (...) {
        _exit(1);
      }
      _exit(0);
    }
  }
  int reads = 0;
  int exit_status[2] = {-1, -1};
  bool running = true;
  while (running) {
    const std::string seen = Read(path);
    ASSERT_TRUE(seen == a || seen == b) << "a read of " << seen.size() << " bytes";
    ++reads;
    running = false;
    for (int k = 0; k < 2; ++k) {
      if (exit_status[k] >= 0) continue;
      int status = 0;
      if (waitpid(children[k], &status, WNOHANG) == children[k]) {
        exit_status[k] = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
      } else {
        running = true;
      }
    }
  }
  EXPECT_EQ(exit_status[0], 0);
  EXPECT_EQ(exit_status[1], 0);
  const std::string last = Read(path);
  EXPECT_TRUE(last == a || last == b);
  EXPECT_GT(reads, 0);
  EXPECT_EQ(FilesIn(dir), 1);
}

}  // namespace
}  // namespace packbot::geometry
