// docksim — output directories: a command never mixes its files with an earlier run's.
//
// A command that writes a directory (run, train, report --out) first calls check_output_dir():
// a directory that exists and holds anything (besides `kept` entries) is refused with one line
// naming the option and the directory (std::invalid_argument: exit status 2, before anything
// is written), unless the user gave --force. --force replaces the directory whole, and only a
// docksim output directory: one that holds one of `markers` (summary.json, config.json, ...),
// never "/", the home directory, the working directory or one of its parents.
//
// Two ways to replace it:
//   StagedDir   (run, report): the new outputs go to a fresh sibling directory, swapped in by
//               commit() at the end; a refused or failed command leaves the old one untouched
//               (and a new directory appears only complete).
//   clear_output_dir (train): removes the old contents first, so that an interrupted training
//               keeps its checkpoint at its own path and continues with --resume.
#pragma once

#include <string>
#include <vector>

namespace docksim {

struct OutputDirRules {
  std::string option = "--out";         // the option named in messages
  // Entries of which one shows a docksim output directory (what run, train, eval, report and
  // sweep write).
  std::vector<std::string> markers = {"summary.json", "events.csv",    "config.json", "checkpoint.npz",
                                      "train_log.csv", "eval_log.csv", "eval.json",   "report.md",
                                      "sweep_cell.json"};
  std::vector<std::string> kept;        // entries neither counted nor removed (a sweep cell's own files)
};

// True if `dir` exists and holds an entry that is not in rules.kept.
bool output_dir_occupied(const std::string& dir, const OutputDirRules& rules);

// Throws std::invalid_argument when `dir` may not be written: occupied without `force`, or
// `force` on a directory that is not a docksim output directory or is a protected path.
// `also` names the other way out in the message (e.g. "--resume to continue it").
void check_output_dir(const std::string& dir, const OutputDirRules& rules, bool force, const std::string& also = "");

// Removes every entry of `dir` but rules.kept (call check_output_dir with force first).
void clear_output_dir(const std::string& dir, const OutputDirRules& rules);

class StagedDir {
 public:
  // Writes go to path(), a fresh sibling "<dir>.tmp.<pid>.<n>" that commit() moves to `dir`:
  // `dir` appears (or changes) only complete, and a killed command leaves at most the sibling.
  explicit StagedDir(std::string dir);
  ~StagedDir();  // not committed: removes the sibling, the old directory untouched
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;
  const std::string& path() const { return path_; }
  const std::string& dir() const { return dir_; }
  // Renames the old directory (if any) aside, the new one to its name, then removes the old one
  // (std::runtime_error naming the paths if a rename fails; the old one is then put back).
  void commit();

 private:
  std::string dir_, path_;
  bool committed_ = false;
};

// Throws std::runtime_error (exit status 1) naming `option` (if any), `path` and the system's reason when
// `path` (a file or directory docksim will create or replace) cannot be made: the nearest
// existing directory above it refuses a new entry (read-only file system, permissions, a full
// inode table, ...) or something above it is not a directory. It creates a uniquely named probe
// file there and removes it at once. Commands call it before any work, so that an evaluation,
// render or run of an hour does not fail only when it writes its results. Exists-and-is-a-
// directory checks for a file output are the caller's (they are exit status 2: bad input).
void check_can_create(const std::string& path, const std::string& option);

// One writer per directory: an exclusive lock on the directory itself (flock on its descriptor,
// opened close-on-exec), held until destruction; the kernel drops it when the process dies, so a
// killed writer never leaves a stale lock and there is no lock file to clean up. Creates `dir`
// if needed. Throws std::invalid_argument (exit status 2) naming `option` and the directory when
// another process holds it, std::runtime_error with the system's reason when it cannot be opened.
// (flock on NFS is mapped to byte-range locks by Linux; not tested there.)
class DirLock {
 public:
  DirLock(const std::string& dir, const std::string& option);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace docksim
