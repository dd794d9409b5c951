// Checks on written figures shared by the render tests: a minimal XML well-formedness check and
// the PNG header fields.
#pragma once

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace erlangen::test {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline long count_of(const std::string& text, const std::string& needle) {
  long n = 0;
  for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) ++n;
  return n;
}

// "" when `xml` is a single well-formed element tree (tags balanced and properly nested,
// attribute values quoted, no raw '<' or '&' outside markup except entity references),
// otherwise what is wrong. Enough for our own SVG writer, not a general XML parser.
inline std::string xml_problem(const std::string& xml) {
  std::vector<std::string> open;
  int roots = 0;
  std::size_t i = 0;
  auto is_name = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == ':' || c == '_'; };
  while (i < xml.size()) {
    if (xml[i] == '&') {
      const auto semi = xml.find(';', i);
      const std::string entity = semi == std::string::npos ? "" : xml.substr(i, semi - i + 1);
      if (entity != "&amp;" && entity != "&lt;" && entity != "&gt;" && entity != "&quot;")
        return "bad entity at " + std::to_string(i);
      i = semi + 1;
      continue;
    }
    if (xml[i] != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(xml[i]))) return "text outside the root";
      ++i;
      continue;
    }
    const bool closing = i + 1 < xml.size() && xml[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_start = j;
    while (j < xml.size() && is_name(xml[j])) ++j;
    const std::string name = xml.substr(name_start, j - name_start);
    if (name.empty()) return "tag without a name at " + std::to_string(i);
    // attributes: name="value"
    while (true) {
      while (j < xml.size() && std::isspace(static_cast<unsigned char>(xml[j]))) ++j;
      if (j >= xml.size()) return "unterminated tag <" + name;
      if (xml[j] == '>' || (xml[j] == '/' && j + 1 < xml.size() && xml[j + 1] == '>')) break;
      if (closing) return "attributes in closing tag </" + name;
      const std::size_t a = j;
      while (j < xml.size() && is_name(xml[j])) ++j;
      if (j == a || j + 1 >= xml.size() || xml[j] != '=' || xml[j + 1] != '"')
        return "bad attribute in <" + name + " at " + std::to_string(j);
      const auto end_quote = xml.find('"', j + 2);
      if (end_quote == std::string::npos) return "unterminated attribute in <" + name;
      const std::string value = xml.substr(j + 2, end_quote - j - 2);
      if (value.find('<') != std::string::npos) return "'<' in an attribute of <" + name;
      j = end_quote + 1;
    }
    const bool self_closing = xml[j] == '/';
    i = j + (self_closing ? 2 : 1);
    if (closing) {
      if (open.empty() || open.back() != name) return "mismatched </" + name + ">";
      open.pop_back();
    } else if (!self_closing) {
      if (open.empty()) ++roots;
      open.push_back(name);
    } else if (open.empty()) {
      ++roots;
    }
    if (roots > 1) return "more than one root element";
  }
  if (!open.empty()) return "unclosed <" + open.back() + ">";
  if (roots != 1) return "no root element";
  return "";
}

struct PngHeader {
  bool signature_ok = false;
  std::uint32_t width = 0, height = 0;
};

// The 8-byte signature, then the IHDR chunk: length (4), "IHDR", width and height big-endian.
inline PngHeader png_header(const std::filesystem::path& path) {
  const std::string bytes = read_text(path);
  PngHeader h;
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 24) return h;
  h.signature_ok =
      bytes.compare(0, 8, reinterpret_cast<const char*>(signature), 8) == 0 && bytes.compare(12, 4, "IHDR") == 0;
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  h.width = be32(16);
  h.height = be32(20);
  return h;
}

}  // namespace erlangen::test
