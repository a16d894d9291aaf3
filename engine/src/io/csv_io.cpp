#include "docksim/csv_io.h"

#include "docksim/input_limits.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "docksim/error.h"

namespace docksim {

namespace {

std::vector<std::pair<std::string, int>> split_cells(const std::string& line) {
  std::vector<std::pair<std::string, int>> cells;  // text, 1-based column
  std::size_t start = 0;
  while (true) {
    std::size_t comma = line.find(',', start);
    std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    std::size_t a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
    int col = static_cast<int>(start) + 1;
    if (a == std::string::npos) cell.clear();
    else { cell = cell.substr(a, b - a + 1); col += static_cast<int>(a); }
    cells.emplace_back(cell, col);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

CsvTable read_numeric_csv(const std::string& path) {
  check_file_size(path, kMaxCsvFileBytes, "CSV file");
  std::ifstream in(path);
  if (!in) throw LoadError({path, 0, 0}, "", "cannot open file (missing or unreadable)");
  CsvTable t;
  t.file = path;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    auto cells = split_cells(line);
    if (t.header.empty()) {
      for (auto& [text, col] : cells) {
        if (text.empty()) throw LoadError({path, line_no, col}, "header", "empty column name");
        t.header.push_back(text);
      }
      continue;
    }
    if (cells.size() != t.header.size())
      throw LoadError({path, line_no, 1}, "", fmt::format("wrong number of columns (got {}, expected {} as in the header)",
                                                          cells.size(), t.header.size()));
    std::vector<double> row;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const auto& [text, col] = cells[i];
      double v = 0.0;
      auto res = std::from_chars(text.data(), text.data() + text.size(), v);
      if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size() || !std::isfinite(v))
        throw LoadError({path, line_no, col}, t.header[i], fmt::format("expected a finite number (got '{}')", text));
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
    t.row_lines.push_back(line_no);
  }
  if (t.header.empty()) throw LoadError({path, 1, 1}, "", "file is empty (expected a header line)");
  return t;
}

void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot open {} to flush it: {}", path, std::strerror(errno)));
  const int rc = ::fsync(fd), err = errno;
  ::close(fd);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot flush {} to the disk: {}", path, std::strerror(err)));
}

int probe_write_error(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return errno;
  const char byte = 0;
  int err = ::write(fd, &byte, 1) < 0 ? errno : 0;
  if (err == 0 && ::fsync(fd) != 0) err = errno;
  ::close(fd);
  return err;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(unique_temp_name(path_)) {
  const auto parent = std::filesystem::path(path_).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (std::filesystem::is_directory(path_, ec)) throw std::runtime_error(fmt::format("cannot write {}: it is a directory", path_));
  errno = 0;
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error(fmt::format("cannot write {}: {}", path_, errno ? std::strerror(errno) : "open failed"));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
  forget_temp(tmp_);
}

void AtomicFile::commit() {
  errno = 0;
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  const int err = errno;
  out_.close();
  std::error_code ec;
  if (!ok || !out_) {
    // The stream failed at some earlier write; errno of that moment is gone: ask the file system.
    const int why = err ? err : probe_write_error(tmp_);
    std::filesystem::remove(tmp_, ec);
    throw std::runtime_error(fmt::format("writing {} failed: {}", path_,
                                         why ? std::strerror(why) : "write error (the system gave no reason)"));
  }
  try {
    sync_file(tmp_);
  } catch (...) {
    std::filesystem::remove(tmp_, ec);
    throw;
  }
  rename_temp(tmp_, path_, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
    throw std::runtime_error(fmt::format("cannot rename {} to {}: {}", tmp_, path_, ec.message()));
  }
  committed_ = true;
}

std::string format_double(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace docksim
