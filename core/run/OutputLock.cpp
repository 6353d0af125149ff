#include "OutputLock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ancf {

namespace {

bool processAlive(long pid) { return pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace

OutputLock::OutputLock(const std::string& dir, const std::string& what) : path_(dir + "/.ancf-lock") {
  std::filesystem::create_directories(dir);
  const std::string mine = std::to_string(static_cast<long>(getpid())) + "\n" + what + "\n";
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const ssize_t n = write(fd, mine.data(), mine.size());
      close(fd);
      if (n != static_cast<ssize_t>(mine.size())) {
        std::filesystem::remove(path_);
        throw std::runtime_error("cannot write the lock " + path_);
      }
      return;
    }
    if (errno != EEXIST) throw std::runtime_error("cannot lock " + dir + ": " + std::strerror(errno));
    std::ifstream in(path_);
    long pid = 0;
    std::string scene;
    in >> pid;
    std::getline(in >> std::ws, scene);
    if (processAlive(pid))
      throw std::runtime_error(dir + " is in use by another run (process " + std::to_string(pid) + ", " + scene +
                               "); wait for it to end, or write elsewhere with --out");
    std::error_code ec;  // a lock left by a run that was killed: take it over
    std::filesystem::remove(path_, ec);
  }
  throw std::runtime_error("cannot lock " + dir + ": another run keeps taking it");
}

OutputLock::~OutputLock() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace ancf
