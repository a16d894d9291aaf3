// docksim render — PNG files through libpng's simplified API (png_image), which reports errors
// in png_image::message instead of longjmp, so no setjmp crosses C++ frames.
#include <png.h>
#include <fcntl.h>
#include <unistd.h>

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
  // A temporary unique to this process and call (temp_files.h: two writers of one path never
  // share it, a stopped command removes it), flushed to the disk before the rename.
  const std::string tmp = unique_temp_name(path);
  struct Forget {  // on every way out (a successful rename has forgotten it already)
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
  std::error_code ec;
  rename_temp(tmp, path, ec);
  if (ec) {
    const std::string reason = ec.message();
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
