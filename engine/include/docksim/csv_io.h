// docksim — CSV in and out. Reading checks every cell and names file:line:col on error;
// writing goes to a temporary file renamed into place on commit(), so a failed or
// interrupted run never leaves a half-written output.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "docksim/temp_files.h"  // unique_temp_name, rename_temp (AtomicFile's temporaries)

namespace docksim {

struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  // every row has header.size() finite numbers
  std::vector<int> row_lines;             // 1-based line of each row in the file
};

// Reads a CSV with a header line and numeric rows. Blank lines and lines starting with '#'
// are skipped. Throws LoadError.
CsvTable read_numeric_csv(const std::string& path);

// A file written through a temporary name and renamed into place by commit().
// Without commit() (e.g. an exception) the temporary is removed and `path` is untouched.
// The temporary's name is unique to the process and the object (unique_temp_name), so two
// writers of the same path never share one; commit() flushes the data to the disk (fsync)
// before the rename, so a crash leaves the old file or the new one, never a torn one. Errors
// name the path and the system's reason ("No space left on device").
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ofstream& out() { return out_; }
  void commit();  // throws std::runtime_error if the write or the rename failed

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// fsync of a closed file's data (throws std::runtime_error with the system's reason).
void sync_file(const std::string& path);

// Why writing to `path` fails now: the errno of appending one byte to it and flushing (ENOSPC on
// a full disk, EIO, ...), or 0 when that works. A buffered stream reports a failed write only
// later, after errno has been overwritten; AtomicFile asks this for the system's reason.
int probe_write_error(const std::string& path);

// Shortest text that reads back to the same double ("%.17g" trimmed by std::to_chars).
std::string format_double(double v);

}  // namespace docksim
