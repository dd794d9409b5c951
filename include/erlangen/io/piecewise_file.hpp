// A file written in pieces: text is appended to `text` and handed to the file whenever it holds
// 1 MB, so that a large document is written without holding it whole in memory (the OBJ meshes,
// two of them written by `structure` beside its atlas, and atlas.json, written while the
// figures' thread draws: their whole text would raise the run's peak memory).
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace erlangen {

class PiecewiseFile {
 public:
  // Opens `path` for writing (binary, truncated).
  // \throw InputError "PATH: cannot write (REASON)" when it cannot be opened.
  explicit PiecewiseFile(const std::string& path);
  PiecewiseFile(const PiecewiseFile&) = delete;
  PiecewiseFile& operator=(const PiecewiseFile&) = delete;
  // Closes the file without writing what `text` still holds (a writer that threw leaves it).
  ~PiecewiseFile();

  // Writes `text` out and clears it once it holds a piece; cheap to call after every element.
  void flush_when_full() {
    if (text.size() >= kPiece) flush();
  }
  // Writes the rest of `text` and closes the file.
  // \throw InputError "PATH: cannot write (REASON)" when a write or the close fails.
  void close();

  std::string text;

 private:
  static constexpr std::size_t kPiece = std::size_t(1) << 20;
  void flush();
  std::string path_;
  std::FILE* file_;
};

// Writes `text` to `path` whole (the JSON documents), with the same checks as PiecewiseFile: a
// file that cannot be opened, written or closed gives "PATH: cannot write (REASON)", never a
// silently missing or truncated output.
// \throw InputError
void write_text_file(const std::string& path, std::string text);

}  // namespace erlangen
