// docksim render — PNG files through libpng's simplified API (png_image), which reports errors
// in png_image::message instead of longjmp, so no setjmp crosses C++ frames.
#include <png.h>
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "docksim/render.h"
#include "docksim/temp_files.h"

namespace docksim {

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != std::size_t(image.width) * image.height * 4)
    throw std::invalid_argument("write_png: " + path + ": image is " + std::to_string(image.width) +
                                "x" + std::to_string(image.height) + " with " +
                                std::to_string(image.rgba.size()) + " bytes (expected w*h*4)");
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_RGBA;
  // A temporary unique to this process and call (two writers of one path never share it; the
  // renderer sits below libdocksim, so not docksim/csv_io.h's unique_temp_name), flushed to the
  // disk before the rename.
  static std::atomic<unsigned long> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
  register_temp(tmp);  // removed if the command is stopped (temp_files.h)
  struct Forget {
    const std::string& name;
    ~Forget() { forget_temp(name); }
  } forget{tmp};
  if (!png_image_write_to_file(&png, tmp.c_str(), 0, image.rgba.data(), 0, nullptr)) {
    std::remove(tmp.c_str());
    throw std::runtime_error("write_png: " + path + ": " + png.message);
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    std::remove(tmp.c_str());
    throw std::runtime_error("write_png: " + path + ": cannot flush it to the disk: " + reason);
  }
  ::close(fd);
  int renamed;
  {
    std::lock_guard<std::mutex> g(temp_files_lock());
    renamed = std::rename(tmp.c_str(), path.c_str());
  }
  if (renamed != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error("write_png: " + path + ": cannot rename the temporary file over it: " + reason);
  }
}

Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw std::runtime_error("read_png: " + path + ": " + png.message);
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = int(png.width);
  image.height = int(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    png_image_free(&png);
    throw std::runtime_error("read_png: " + path + ": " + png.message);
  }
  return image;
}

}  // namespace docksim
