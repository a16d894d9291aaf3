// AtomicFile, the writer behind every CSV, JSON and .npz docksim writes: a temporary unique to
// each writer (two writers of one path never tear each other's file), nothing left behind, and
// errors that name the path and the system's reason.
#include <gtest/gtest.h>

#include <cerrno>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "docksim/csv_io.h"

namespace fs = std::filesystem;
using docksim::AtomicFile;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("docksim_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int files_in(const fs::path& d) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  return n;
}

}  // namespace

TEST(AtomicFile, TwoWritersOfOnePathNeverShareATemporary) {
  const fs::path d = fresh_dir("two");
  const std::string path = (d / "summary.json").string();
  {
    AtomicFile a(path), b(path);
    EXPECT_EQ(files_in(d), 2) << "each writer has its own temporary";
    a.out() << std::string(100000, 'a');
    b.out() << std::string(100000, 'b');
    b.commit();
    EXPECT_EQ(text_of(path), std::string(100000, 'b'));
    a.commit();
  }
  EXPECT_EQ(text_of(path), std::string(100000, 'a')) << "the last commit wins, whole";
  EXPECT_EQ(files_in(d), 1) << "no temporary left behind";
  fs::remove_all(d);
}

TEST(AtomicFile, WithoutCommitThePathIsUntouchedAndNothingIsLeft) {
  const fs::path d = fresh_dir("abort");
  const std::string path = (d / "train_log.csv").string();
  std::ofstream(path) << "old";
  {
    AtomicFile f(path);
    f.out() << "half of a new fi";
  }
  EXPECT_EQ(text_of(path), "old");
  EXPECT_EQ(files_in(d), 1);
  fs::remove_all(d);
}

TEST(AtomicFile, ErrorsNameThePathAndTheReason) {
  const fs::path d = fresh_dir("errors");
  fs::create_directories(d / "a_directory");
  try {
    AtomicFile f((d / "a_directory").string());
    ADD_FAILURE() << "wrote over a directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a_directory: it is a directory"), std::string::npos) << e.what();
  }
  std::ofstream(d / "plain_file") << "x";
  try {
    AtomicFile f((d / "plain_file" / "out.csv").string());
    ADD_FAILURE() << "wrote below a regular file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("plain_file/out.csv: Not a directory"), std::string::npos) << e.what();
  }
  fs::remove_all(d);
}

// A full disk is reported as one: the buffered stream fails long after the write that hit
// ENOSPC, so AtomicFile asks the file system again (probe_write_error). /dev/full is a device
// whose every write fails with ENOSPC; a writable file probes clean.
TEST(AtomicFile, AFullDiskIsNamedAsOne) {
  EXPECT_EQ(docksim::probe_write_error("/dev/full"), ENOSPC);
  const fs::path d = fresh_dir("probe");
  std::ofstream(d / "ok") << "x";
  EXPECT_EQ(docksim::probe_write_error((d / "ok").string()), 0);
  EXPECT_EQ(fs::file_size(d / "ok"), 2u);  // the probe appends one byte: only ever to a temporary
  EXPECT_EQ(docksim::probe_write_error((d / "missing" / "x").string()), ENOENT);
  fs::remove_all(d);
}
