// Reading a whole text file with a size limit: a scene, a checkpoint or a request that is
// /dev/zero, an endless FIFO or a file of gigabytes is refused with a sentence after at most
// `limit` bytes, instead of growing memory until std::bad_alloc (issue 23, item 15).
#pragma once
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

/// "is larger than 256 MiB, more than WHAT can be": the sentence of a refused file.
inline std::string tooLargeSentence(std::size_t limit, const std::string& what) {
  return "is larger than " + formatNumber(double(limit) / double(1 << 20), 4) + " MiB, more than " + what +
         " can be (is it the file you meant? /dev/zero, a FIFO that never ends, a log?)";
}

}  // namespace ancf
