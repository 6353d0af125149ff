// Movies from streamed frames: raw RGB piped to Debian's ffmpeg (libx264 for .mp4, libtheora
// for .ogv), frame by frame, none kept in memory. The file appears under its name only when it
// is complete (temp file, then rename).
#pragma once
#include <cstdio>
#include <string>

#include "AtomicFile.hpp"
#include "Frame.hpp"

namespace ancf::render {

class MovieWriter {
 public:
  /// Starts ffmpeg; throws std::runtime_error where the extension is neither .mp4 nor .ogv or
  /// ffmpeg cannot be started.
  MovieWriter(const std::string& path, int width, int height, double fps);
  ~MovieWriter();  ///< abandons an unfinished movie (removes the temp file)
  void add(const Frame& f);
  /// Finish encoding and move the file into place; throws where ffmpeg failed.
  void close();
  int frames() const { return frames_; }

 private:
  std::string path_;
  AtomicFile file_;  ///< ffmpeg writes its temporary file
  int width_, height_, frames_ = 0;
  FILE* pipe_ = nullptr;
};

}  // namespace ancf::render
