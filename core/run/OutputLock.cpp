#include "OutputLock.hpp"

#include "AtomicFile.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace ancf {

// The lock is flock() on DIR/.ancf-lock, held for the whole run: the kernel releases it when the
// process ends in any way (a killed run leaves no lock behind, and no two runs can both take
// over a stale one). The file's text (process id, scene) is only for the message.
OutputLock::OutputLock(const std::string& dir, const std::string& what) : path_(dir + "/.ancf-lock") {
  makeFolder(dir);
  fd_ = open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot lock " + dir + ": " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::ifstream in(path_);
    long pid = 0;
    std::string scene;
    in >> pid;
    std::getline(in >> std::ws, scene);
    close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw std::runtime_error(dir + " is in use by another run (process " + std::to_string(pid) + ", " + scene +
                               "); wait for it to end, or write elsewhere with --out");
    throw std::runtime_error("cannot lock " + dir + ": " + std::strerror(err));
  }
  const std::string mine = std::to_string(static_cast<long>(getpid())) + "\n" + what + "\n";
  if (ftruncate(fd_, 0) != 0 || pwrite(fd_, mine.data(), mine.size(), 0) != static_cast<ssize_t>(mine.size())) {
    close(fd_);
    fd_ = -1;
    throw std::runtime_error("cannot write the lock " + path_);
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) close(fd_);  // releases the lock; the text is read only while someone holds it
}

}  // namespace ancf
