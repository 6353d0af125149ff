#include "AtomicFile.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace ancf {

namespace {

/// The file a write to path lands in: a symlink's target (the link stays a link), never a
/// folder or a device.
std::string regularTarget(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p(path);
  if (fs::is_symlink(fs::symlink_status(p, ec))) {
    const fs::path target = fs::read_symlink(p, ec);
    if (!ec) p = target.is_absolute() ? target : p.parent_path() / target;
  }
  const fs::file_status st = fs::status(p, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw std::runtime_error("cannot write " + path + ": it is " +
                             (fs::is_directory(st) ? std::string("a folder") : std::string("not a regular file")) +
                             ", and only regular files are written");
  return p.string();
}

}  // namespace

AtomicFile::AtomicFile(std::string path, const std::string& suffix)
    : path_(regularTarget(path)), tmp_(path_ + suffix) {}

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

void makeFolder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(dir, ec)) && !fs::exists(dir, ec))
    throw std::runtime_error("cannot make the folder " + dir + ": it is a link to " + fs::read_symlink(dir, ec).string() +
                             ", which does not exist (make the link's target, or give another folder)");
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw std::runtime_error("cannot make the folder " + dir + ": a file of that name is in the way");
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot make the folder " + dir + ": " + ec.message());
}

std::string cannotWriteSentence(const std::string& path) {
  const int err = errno;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return "cannot write " + path + ": it is a folder, not a file (move it away, or write elsewhere)";
  return "cannot write " + path + (err ? std::string(": ") + std::strerror(err) : std::string());
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  {
    errno = 0;
    std::ofstream f(file.temporaryPath(), std::ios::binary | std::ios::trunc);
    if (f) {
      f << text;
      f.close();
    }
    if (!f) {
      const int err = errno;
      // The file asked for, not its temporary name (issue 23, item 28: a GUI save named the .tmp).
      throw std::runtime_error("cannot write " + file.path() + (err ? std::string(": ") + std::strerror(err) : ""));
    }
  }
  file.commit();
}

}  // namespace ancf
