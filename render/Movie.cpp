#include "Movie.hpp"

#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace ancf::render {

namespace {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

MovieWriter::MovieWriter(const std::string& path, int width, int height, double fps)
    : path_(path), file_(path), width_(width), height_(height) {
  const std::string ext = std::filesystem::path(path).extension().string();
  std::string codec;
  if (ext == ".mp4") codec = "-c:v libx264 -preset veryfast -crf 20 -pix_fmt yuv420p -movflags +faststart -f mp4";
  else if (ext == ".ogv") codec = "-c:v libtheora -q:v 7 -pix_fmt yuv420p -f ogg";
  else throw std::runtime_error("a movie must end in .mp4 or .ogv, not \"" + ext + "\"");
  if (width % 2 || height % 2) throw std::runtime_error("movie frames need an even width and height");
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0)
    throw std::runtime_error("ffmpeg is not installed (Debian: apt-get install ffmpeg); no movie can be written");
  // A dead encoder must not kill us with SIGPIPE: a failed write reports it instead.
  std::signal(SIGPIPE, SIG_IGN);
  const std::string cmd = "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " +
                          std::to_string(width) + "x" + std::to_string(height) + " -r " + std::to_string(fps) +
                          " -i - " + codec + " " + quote(file_.temporaryPath());
  pipe_ = popen(cmd.c_str(), "w");
  if (!pipe_) throw std::runtime_error("cannot start ffmpeg (is the ffmpeg package installed?)");
}

MovieWriter::~MovieWriter() {
  if (pipe_) {
    pclose(pipe_);
    file_.discard();
  }
}

void MovieWriter::add(const Frame& f) {
  if (!pipe_) throw std::runtime_error("the movie is closed");
  if (f.width != width_ || f.height != height_) throw std::runtime_error("a frame of another size");
  if (std::fwrite(f.rgb.data(), 1, f.rgb.size(), pipe_) != f.rgb.size())
    throw std::runtime_error("ffmpeg stopped taking frames");
  ++frames_;
}

void MovieWriter::close() {
  if (!pipe_) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    file_.discard();
    throw std::runtime_error("ffmpeg failed to encode " + path_ + " (exit status " +
                             std::to_string(WEXITSTATUS(status)) + ")");
  }
  file_.commit();
}

}  // namespace ancf::render
