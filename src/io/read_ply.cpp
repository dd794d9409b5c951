// Stanford PLY: ascii, binary_little_endian and binary_big_endian. Only vertex x/y/z and the face
// vertex_indices (or vertex_index) list are kept; every other property and element is read past,
// so its bytes are still checked for truncation.
#include "soup_builder.hpp"
#include "text_scanner.hpp"

#include "erlangen/io/read_mesh.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <vector>

namespace erlangen {
namespace {

using io_detail::fail;
using io_detail::printable;
using io_detail::quote;

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool parse_type(std::string_view name, Type& type) {
  struct Entry {
    std::string_view name;
    Type type;
  };
  static constexpr Entry kTypes[] = {
      {"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::UInt8},    {"uint8", Type::UInt8},
      {"short", Type::Int16},   {"int16", Type::Int16},     {"ushort", Type::UInt16},  {"uint16", Type::UInt16},
      {"int", Type::Int32},     {"int32", Type::Int32},     {"uint", Type::UInt32},    {"uint32", Type::UInt32},
      {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64}};
  for (const Entry& e : kTypes)
    if (e.name == name) {
      type = e.type;
      return true;
    }
  return false;
}

std::size_t type_size(Type t) {
  switch (t) {
    case Type::Int8:
    case Type::UInt8: return 1;
    case Type::Int16:
    case Type::UInt16: return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32: return 4;
    case Type::Float64: return 8;
  }
  return 0;
}

bool is_integer(Type t) { return t != Type::Float32 && t != Type::Float64; }

struct Property {
  std::string name;
  bool is_list = false;
  Type count_type = Type::UInt8;  // lists only
  Type type = Type::Float32;      // the scalar, or the list items
};

struct Element {
  std::string name;
  long long count = 0;
  long line = 0;  // header line, for messages about the declaration
  std::vector<Property> properties;
};

enum class Encoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

// Where the reader puts what it keeps: property index of x, y, z in the vertex element and of the
// index list in the face element (-1 when absent).
struct Layout {
  int vertex_element = -1, face_element = -1;
  int xyz[3] = {-1, -1, -1};
  int indices = -1;
};

// Reads binary scalars with bounds checks; a short read reports the element being read.
class BinaryReader {
 public:
  BinaryReader(std::string_view bytes, bool swap) : p_(bytes.data()), end_(bytes.data() + bytes.size()), swap_(swap) {}

  std::size_t remaining() const { return std::size_t(end_ - p_); }

  // False when fewer than sizeof(type) bytes remain.
  bool read(Type t, double& value) {
    switch (t) {
      case Type::Int8: return get<std::int8_t>(value);
      case Type::UInt8: return get<std::uint8_t>(value);
      case Type::Int16: return get<std::int16_t>(value);
      case Type::UInt16: return get<std::uint16_t>(value);
      case Type::Int32: return get<std::int32_t>(value);
      case Type::UInt32: return get<std::uint32_t>(value);
      case Type::Float32: return get<float>(value);
      case Type::Float64: return get<double>(value);
    }
    return false;
  }

  bool skip(std::size_t n) {
    if (remaining() < n) return false;
    p_ += n;
    return true;
  }

 private:
  template <class T>
  bool get(double& value) {
    if (remaining() < sizeof(T)) return false;
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, p_, sizeof(T));
    if (swap_) std::reverse(raw, raw + sizeof(T));
    T x;
    std::memcpy(&x, raw, sizeof(T));
    value = static_cast<double>(x);
    p_ += sizeof(T);
    return true;
  }

  const char* p_;
  const char* end_;
  bool swap_;
};

// Names come from the file's header: printable() bounds them (a mutated header can hold any bytes).
std::string element_name(const Element& e, long long i) { return printable(e.name) + " " + std::to_string(i); }

// Converts a list count or vertex index read as double (exact for every binary integer PLY type;
// a float type's value beyond long long's range becomes its bound, which every check refuses).
long long to_integer(double x) {
  if (!(x > -9.2e18)) return std::numeric_limits<long long>::min();
  if (!(x < 9.2e18)) return std::numeric_limits<long long>::max();
  return static_cast<long long>(x);
}

struct Header {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;
  long body_line = 0;  // line number of the first body line (ascii)
};

Header parse_header(std::string_view bytes, const std::string& source) {
  Header h;
  io_detail::LineScanner lines(bytes, source);
  std::string_view line;
  if (!lines.next(line) || line != "ply")
    fail(source, 1, "not a PLY file: first line is " + quote(line) + " (expected 'ply')");
  bool have_format = false, have_end = false;
  while (lines.next(line)) {
    const long ln = lines.line_number();
    io_detail::Tokens tokens(line);
    const std::string_view keyword = tokens.next();
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (have_format) fail(source, ln, "second format line");
      const std::string_view name = tokens.next();
      if (name == "ascii") h.encoding = Encoding::Ascii;
      else if (name == "binary_little_endian") h.encoding = Encoding::BinaryLittleEndian;
      else if (name == "binary_big_endian") h.encoding = Encoding::BinaryBigEndian;
      else
        fail(source, ln,
             "unknown PLY format " + quote(name) + " (expected ascii, binary_little_endian or binary_big_endian)");
      const std::string_view version = tokens.next();
      if (version != "1.0" && version != "1")
        fail(source, ln, "unsupported PLY version " + quote(version) + " (expected 1.0)");
      have_format = true;
      continue;
    }
    if (!have_format) fail(source, ln, "missing format line before " + quote(line));
    if (keyword == "element") {
      Element e;
      e.name = std::string(tokens.next());
      const std::string_view count = tokens.next();
      if (e.name.empty() || !io_detail::parse_integer(count, e.count) || e.count < 0 || !tokens.at_end())
        fail(source, ln, "bad element line " + quote(line) + " (expected 'element NAME COUNT')");
      e.line = ln;
      h.elements.push_back(std::move(e));
    } else if (keyword == "property") {
      if (h.elements.empty()) fail(source, ln, "property before the first element");
      Property p;
      std::string_view type = tokens.next();
      if (type == "list") {
        p.is_list = true;
        const std::string_view count_type = tokens.next();
        if (!parse_type(count_type, p.count_type)) fail(source, ln, "unsupported property type " + quote(count_type));
        if (!is_integer(p.count_type))
          fail(source, ln, "list count type " + quote(count_type) + " is not an integer type");
        type = tokens.next();
      }
      if (!parse_type(type, p.type)) fail(source, ln, "unsupported property type " + quote(type));
      p.name = std::string(tokens.next());
      if (p.name.empty() || !tokens.at_end()) fail(source, ln, "bad property line " + quote(line));
      h.elements.back().properties.push_back(std::move(p));
    } else if (keyword == "end_header") {
      have_end = true;
      break;
    } else {
      fail(source, ln, "unknown PLY header line " + quote(line));
    }
  }
  if (!have_end) fail(source, 0, "header has no end_header line (truncated?)");
  h.body_offset = lines.offset();
  h.body_line = lines.line_number() + 1;
  return h;
}

Layout find_layout(const Header& h, const std::string& source) {
  Layout l;
  for (std::size_t i = 0; i < h.elements.size(); ++i) {
    const Element& e = h.elements[i];
    if (e.name == "vertex" || e.name == "face") {
      int& slot = e.name == "vertex" ? l.vertex_element : l.face_element;
      if (slot >= 0) fail(source, e.line, "second '" + e.name + "' element");
      slot = int(i);
    }
  }
  if (l.vertex_element < 0) fail(source, 0, "no 'vertex' element in the header");
  const Element& v = h.elements[l.vertex_element];
  if (v.count > std::numeric_limits<Index>::max()) fail(source, v.line, "too many vertices");
  for (int k = 0; k < 3; ++k) {
    const char* names[3] = {"x", "y", "z"};
    for (std::size_t p = 0; p < v.properties.size(); ++p)
      if (v.properties[p].name == names[k]) {
        if (v.properties[p].is_list) fail(source, v.line, std::string("vertex property '") + names[k] + "' is a list");
        l.xyz[k] = int(p);
      }
    if (l.xyz[k] < 0) fail(source, v.line, std::string("vertex element has no '") + names[k] + "' property");
  }
  if (l.face_element >= 0) {
    const Element& f = h.elements[l.face_element];
    if (f.count > std::numeric_limits<Index>::max()) fail(source, f.line, "too many faces");
    for (std::size_t p = 0; p < f.properties.size(); ++p)
      if (f.properties[p].is_list &&
          (f.properties[p].name == "vertex_indices" || f.properties[p].name == "vertex_index"))
        l.indices = int(p);
    if (l.indices < 0) fail(source, f.line, "face element has no 'vertex_indices' or 'vertex_index' list");
    if (!is_integer(f.properties[l.indices].type))
      fail(source, f.line, "face list '" + f.properties[l.indices].name + "' does not have an integer item type");
  }
  return l;
}

// Receives the values the reader keeps, whatever the encoding.
class Sink {
 public:
  Sink(io_detail::SoupBuilder& builder, long long vertex_count, const std::string& source)
      : builder_(builder), nv_(vertex_count), source_(source) {}

  void vertex(long long i, const double* xyz, long line) {
    const Vec3 p(xyz[0], xyz[1], xyz[2]);
    io_detail::check_finite(p, source_, line, "vertex", i);
    builder_.soup().positions.push_back(p);
  }

  // Checks the corner count and each index as it is read, so messages name the face.
  void face_size(long long f, long long n, long line) {
    if (n < 3)
      fail(source_, line,
           "face " + std::to_string(f) + " has " + std::to_string(n) + (n == 1 ? " vertex" : " vertices") +
               " (at least 3 needed)");
    corners_.clear();
  }
  void corner(long long f, long long v, long line) {
    if (v < 0 || v >= nv_) fail(source_, line, io_detail::index_out_of_range(f, v, nv_));
    corners_.push_back(static_cast<Index>(v));
  }
  void face_end(long line) { builder_.add_polygon(corners_.data(), corners_.size(), line); }

 private:
  io_detail::SoupBuilder& builder_;
  long long nv_;
  const std::string& source_;
  std::vector<Index> corners_;
};

void read_binary_body(std::string_view body, const Header& h, const Layout& l, Sink& sink, const std::string& source) {
  const bool file_little = h.encoding == Encoding::BinaryLittleEndian;
  BinaryReader in(body, file_little != (std::endian::native == std::endian::little));
  for (std::size_t ei = 0; ei < h.elements.size(); ++ei) {
    const Element& e = h.elements[ei];
    if (e.properties.empty()) continue;  // holds no bytes, however large its count
    const bool is_vertex = int(ei) == l.vertex_element, is_face = int(ei) == l.face_element;
    auto truncated = [&](long long i) {
      fail(source, 0, "file ends in " + element_name(e, i) + " of " + std::to_string(e.count) + " (truncated?)");
    };
    for (long long i = 0; i < e.count; ++i) {
      double xyz[3] = {0, 0, 0};
      for (std::size_t pi = 0; pi < e.properties.size(); ++pi) {
        const Property& p = e.properties[pi];
        if (!p.is_list) {
          double value;
          if (!in.read(p.type, value)) truncated(i);
          if (is_vertex)
            for (int k = 0; k < 3; ++k)
              if (l.xyz[k] == int(pi)) xyz[k] = value;
          continue;
        }
        double count_value;
        if (!in.read(p.count_type, count_value)) truncated(i);
        const long long count = to_integer(count_value);
        const bool keep = is_face && int(pi) == l.indices;
        if (keep) {
          sink.face_size(i, count, 0);
          for (long long k = 0; k < count; ++k) {
            double v;
            if (!in.read(p.type, v)) truncated(i);
            sink.corner(i, to_integer(v), 0);
          }
          sink.face_end(0);
        } else {
          if (count < 0) fail(source, 0, element_name(e, i) + " has a negative list length for " + quote(p.name));
          if (!in.skip(std::size_t(count) * type_size(p.type))) truncated(i);
        }
      }
      if (is_vertex) sink.vertex(i, xyz, 0);
    }
  }
  if (in.remaining() > 0)
    fail(source, 0,
         std::to_string(in.remaining()) + " bytes of data after the last " +
             (h.elements.empty() ? std::string("header line") : h.elements.back().name));
}

void read_ascii_body(std::string_view body, const Header& h, const Layout& l, Sink& sink, const std::string& source) {
  io_detail::LineScanner lines(body, source, h.body_line);
  std::string_view line;
  auto next_line = [&]() {
    while (lines.next(line))
      if (!io_detail::Tokens(line).at_end()) return true;
    return false;
  };
  for (std::size_t ei = 0; ei < h.elements.size(); ++ei) {
    const Element& e = h.elements[ei];
    if (e.properties.empty()) continue;  // would be blank lines, which are skipped anyway
    const bool is_vertex = int(ei) == l.vertex_element, is_face = int(ei) == l.face_element;
    for (long long i = 0; i < e.count; ++i) {
      if (!next_line())
        fail(source, 0,
             "file ends after " + std::to_string(i) + " of " + std::to_string(e.count) + " " +
                 io_detail::plural(io_detail::printable(e.name)) + " (truncated?)");
      const long ln = lines.line_number();
      io_detail::Tokens tokens(line);
      auto value = [&](Type t, const Property& p) {
        const std::string_view tok = tokens.next();
        if (tok.empty())
          fail(source, ln, element_name(e, i) + " has too few values (property " + quote(p.name) + " is missing)");
        double x;
        long long n;
        if (is_integer(t)) {
          if (!io_detail::parse_integer(tok, n))
            fail(source, ln, "bad integer " + quote(tok) + " in " + element_name(e, i));
          return double(n);
        }
        if (!io_detail::parse_double(tok, x))
          fail(source, ln, "bad number " + quote(tok) + " in " + element_name(e, i));
        return x;
      };
      double xyz[3] = {0, 0, 0};
      for (std::size_t pi = 0; pi < e.properties.size(); ++pi) {
        const Property& p = e.properties[pi];
        if (!p.is_list) {
          const double x = value(p.type, p);
          if (is_vertex)
            for (int k = 0; k < 3; ++k)
              if (l.xyz[k] == int(pi)) xyz[k] = x;
          continue;
        }
        // Integers as read, not through a double (2^53 + 1 and 2^63 - 1 would come back as others).
        const auto integer = [&](Type t, const Property& prop) -> long long {
          if (!is_integer(t)) return to_integer(value(t, prop));
          const std::string_view tok = tokens.next();
          long long n;
          if (tok.empty())
            fail(source, ln, element_name(e, i) + " has too few values (property " + quote(prop.name) + " is missing)");
          if (!io_detail::parse_integer(tok, n))
            fail(source, ln, "bad integer " + quote(tok) + " in " + element_name(e, i));
          return n;
        };
        const long long count = integer(p.count_type, p);
        const bool keep = is_face && int(pi) == l.indices;
        if (keep) sink.face_size(i, count, ln);
        else if (count < 0) fail(source, ln, element_name(e, i) + " has a negative list length for " + quote(p.name));
        for (long long k = 0; k < count; ++k) {
          const long long x = integer(p.type, p);
          if (keep) sink.corner(i, x, ln);
        }
        if (keep) sink.face_end(ln);
      }
      if (!tokens.at_end())
        fail(source, ln,
             element_name(e, i) + " has more values than its properties, starting at " + quote(tokens.rest()));
      if (is_vertex) sink.vertex(i, xyz, ln);
    }
  }
  if (next_line()) {
    const long first = lines.line_number();
    long extra = 1;
    while (next_line()) ++extra;
    fail(source, first,
         std::to_string(extra) + (extra == 1 ? " more line" : " more lines") + " after the last " +
             (h.elements.empty() ? std::string("header line") : h.elements.back().name));
  }
}

}  // namespace

PolygonSoup read_ply(std::string_view bytes, const std::string& source) {
  if (bytes.empty()) fail(source, 0, "file is empty");
  const Header h = parse_header(bytes, source);
  const Layout l = find_layout(h, source);
  const long long nv = h.elements[l.vertex_element].count;
  const long long nf = l.face_element >= 0 ? h.elements[l.face_element].count : 0;

  io_detail::SoupBuilder builder(source);
  // Counts from the header are only trusted as far as the file could hold them.
  const std::size_t cap = bytes.size();
  builder.reserve(std::min<std::size_t>(nv, cap / 3), std::min<std::size_t>(nf, cap / 4));
  Sink sink(builder, nv, source);
  const std::string_view body = bytes.substr(h.body_offset);
  if (h.encoding == Encoding::Ascii) read_ascii_body(body, h, l, sink, source);
  else read_binary_body(body, h, l, sink, source);
  return builder.finish(0);
}

}  // namespace erlangen
