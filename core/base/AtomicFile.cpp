#include "AtomicFile.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace ancf {

AtomicFile::AtomicFile(std::string path, const std::string& suffix)
    : path_(std::move(path)), tmp_(path_ + suffix) {}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::commit() {
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw std::runtime_error("cannot write " + path_ + ": " + ec.message());
  done_ = true;
}

void AtomicFile::discard() noexcept {
  if (done_) return;
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
  done_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  {
    std::ofstream f(file.temporaryPath(), std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + file.temporaryPath());
    f << text;
    f.flush();
    if (!f) throw std::runtime_error("cannot write " + file.temporaryPath());
  }
  file.commit();
}

}  // namespace ancf
