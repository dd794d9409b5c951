#include "erlangen/io/piecewise_file.hpp"

#include "erlangen/core/error.hpp"

#include <cerrno>
#include <cstring>
#include <utility>

namespace erlangen {
namespace {

[[noreturn]] void cannot_write(const std::string& path) {
  throw InputError(location_prefix(path) + "cannot write (" + std::strerror(errno) + ")");
}

}  // namespace

PiecewiseFile::PiecewiseFile(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "wb")) {
  if (!file_) cannot_write(path_);
  text.reserve(kPiece + 4096);
}

PiecewiseFile::~PiecewiseFile() {
  if (file_) std::fclose(file_);
}

void PiecewiseFile::close() {
  flush();
  std::FILE* f = std::exchange(file_, nullptr);
  if (std::fclose(f) != 0) cannot_write(path_);
}

void PiecewiseFile::flush() {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) cannot_write(path_);
  text.clear();
}

void write_text_file(const std::string& path, std::string text) {
  PiecewiseFile file(path);
  file.text = std::move(text);
  file.close();
}

}  // namespace erlangen
