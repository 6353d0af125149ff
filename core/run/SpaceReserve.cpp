#include "SpaceReserve.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace ancf {

SpaceReserve::SpaceReserve(std::string dir) : path_(std::move(dir) + "/.ancf-reserve") {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), ec);
  {
    std::ofstream f(path_, std::ios::binary | std::ios::trunc);
    const std::string block(4096, '\0');  // written, not sparse: the blocks are really taken
    for (long n = 0; f && n < kBytes; n += static_cast<long>(block.size())) f.write(block.data(), block.size());
    f.flush();
    held_ = static_cast<bool>(f);
  }
  if (!held_) std::filesystem::remove(path_, ec);
}

void SpaceReserve::release() noexcept {
  if (path_.empty()) return;
  std::error_code ec;
  std::filesystem::remove(path_, ec);
  held_ = false;
}

}  // namespace ancf
