#include "SpaceReserve.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <fstream>
#include <string>
#include <system_error>

namespace ancf {

SpaceReserve::SpaceReserve(std::string dir) : path_(std::move(dir) + "/.ancf-reserve") {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), ec);
  int err = 0;
  {
    errno = 0;
    std::ofstream f(path_, std::ios::binary | std::ios::trunc);
    const std::string block(4096, '\0');  // written, not sparse: the blocks are really taken
    for (long n = 0; f && n < kBytes; n += static_cast<long>(block.size())) f.write(block.data(), block.size());
    f.close();
    held_ = static_cast<bool>(f);
    err = errno;
  }
  if (!held_) {
    std::filesystem::remove(path_, ec);
    throw std::runtime_error("cannot write into " + std::filesystem::path(path_).parent_path().string() +
                             ": not even " + std::to_string(kBytes / 1024) + " KiB can be written there (" +
                             (err ? std::strerror(err) : "write failed") + ")");
  }
}

void SpaceReserve::release() noexcept {
  if (path_.empty()) return;
  std::error_code ec;
  std::filesystem::remove(path_, ec);
  held_ = false;
}

}  // namespace ancf
