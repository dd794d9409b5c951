// Reading a whole input file, the one way every reader does it: a regular file only (a directory,
// a FIFO, a device such as /dev/zero or /dev/urandom, a socket is refused before a byte is read,
// so nothing blocks or grows without bound), read in full, and never more than it held when opened.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace erlangen {

// A file's bytes. Not a std::string: its zero fill costs as much as the read itself for large
// meshes, and the readers only need a string_view.
struct FileContents {
  std::unique_ptr<char[]> data;
  std::size_t size = 0;
  std::string_view view() const { return {data.get(), size}; }
};

// \throw InputError "PATH: cannot open (REASON)", "PATH: not a regular file (a directory)" (or a
// FIFO, a device, a socket), "PATH: cannot read (REASON)", "PATH: the file grew while it was read".
FileContents read_regular_file(const std::string& path);

}  // namespace erlangen
