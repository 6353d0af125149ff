// Reading a whole text file with a size limit: a scene, a checkpoint or a request that is
// /dev/zero, an endless FIFO or a file of gigabytes is refused with a sentence after at most
// `limit` bytes, instead of growing memory until std::bad_alloc (issue 23, item 15).
#pragma once
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>

#include "Format.hpp"

namespace ancf {

/// The largest scene (or `ancf eval` request) file read [bytes]: 256 MiB, far above any
/// scene with explicit nodes that a machine could run.
inline constexpr std::size_t kSceneFileLimit = std::size_t(256) << 20;

/// The stream's whole text, or nullopt where it holds more than `limit` bytes (then at most
/// limit + 1 bytes were read).
inline std::optional<std::string> readUpTo(std::istream& in, std::size_t limit) {
  std::string text;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    const std::size_t got = static_cast<std::size_t>(in.gcount());
    if (text.size() + got > limit) return std::nullopt;
    text.append(buffer, got);
  }
  return text;
}

/// Whether path is a regular file of more than `limit` bytes (said before reading it).
inline bool largerThan(const std::string& path, std::size_t limit) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  return !ec && size > limit;
}

/// The text of a file, or why there is none.
struct FileText {
  enum class Status { Read, CannotOpen, TooLarge, FifoWithoutWriter } status = Status::Read;
  std::string text;
};

/// The whole text of the file at path, at most `limit` bytes. A FIFO is opened without waiting
/// for a writer (std::ifstream would wait forever where none comes): one that has a writer (a
/// shell's <(...)) is read to its end; one that has none is FifoWithoutWriter.
inline FileText readFileUpTo(const std::string& path, std::size_t limit) {
  using S = FileText::Status;
  if (largerThan(path, limit)) return {S::TooLarge, {}};
  std::error_code ec;
  const bool fifo = std::filesystem::is_fifo(path, ec);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (fifo ? O_NONBLOCK : 0));
  if (fd < 0) return {S::CannotOpen, {}};
  if (fifo) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);  // then read as a pipe
  FileText r;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) r.status = S::CannotOpen;
    if (got <= 0) break;
    if (r.text.size() + static_cast<std::size_t>(got) > limit) {
      r.status = S::TooLarge;
      break;
    }
    r.text.append(buffer, static_cast<std::size_t>(got));
  }
  ::close(fd);
  if (r.status == S::Read && fifo && r.text.empty()) r.status = S::FifoWithoutWriter;
  if (r.status != S::Read) r.text.clear();
  return r;
}

/// The sentence of a FIFO that nothing writes into.
inline std::string fifoWithoutWriterSentence() {
  return "is a FIFO that nothing writes into: there is nothing to read, and ancf does not wait for a writer";
}

/// "is larger than 256 MiB, more than WHAT can be": the sentence of a refused file.
inline std::string tooLargeSentence(std::size_t limit, const std::string& what) {
  return "is larger than " + formatNumber(double(limit) / double(1 << 20), 4) + " MiB, more than " + what +
         " can be (is it the file you meant? /dev/zero, a FIFO that never ends, a log?)";
}

}  // namespace ancf
