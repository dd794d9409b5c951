#include "arrays.hpp"

#include "erlangen/core/error.hpp"

#include <cmath>
#include <limits>

namespace erlangen::python {

void refuse(const std::string& message) { throw InputError(message); }

namespace {

// np.asarray(x): lists, tuples and arrays of any order alike.
py::array as_array(const py::handle& x) { return py::module_::import("numpy").attr("asarray")(x); }

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) text += (k ? ", " : "") + std::to_string(a.shape(k));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

std::string dtype_text(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

// A k x 3 array: its shape checked, then converted to a C-ordered array of T.
template <typename T>
py::array_t<T, py::array::c_style | py::array::forcecast> rows_of_3(const py::array& a, const char* name,
                                                                    const char* rows, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    refuse(std::string(name) + " must be an " + rows + " x 3 array of " + what + ", got shape " + shape_text(a));
  return py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
}

}  // namespace

std::vector<Vec3> positions_from(const py::handle& V) {
  const py::array a = as_array(V);
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    refuse("V must be an array of real numbers (vertex positions), got dtype " + dtype_text(a));
  const auto c = rows_of_3<double>(a, "V", "n", "vertex positions");
  std::vector<Vec3> positions(std::size_t(c.shape(0)));
  const double* data = c.data();
  for (std::size_t v = 0; v < positions.size(); ++v) positions[v] = Vec3(data[3 * v], data[3 * v + 1], data[3 * v + 2]);
  return positions;
}

std::vector<std::array<long long, 3>> triangles_from(const py::handle& F) {
  const py::array a = as_array(F);
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u')
    refuse("F must be an array of integer vertex indices (int32 or int64), got dtype " + dtype_text(a));
  if (kind == 'u' && a.itemsize() == 8) {
    // uint64 indices beyond the int64 range would wrap to negative ones: check them first.
    const auto u = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>::ensure(a);
    for (py::ssize_t k = 0; k < u.size(); ++k)
      if (u.data()[k] > std::uint64_t(std::numeric_limits<long long>::max()))
        refuse("F holds the vertex index " + std::to_string(u.data()[k]) + ", beyond any vertex");
  }
  const auto c = rows_of_3<long long>(a, "F", "m", "vertex indices (one triangle per row)");
  std::vector<std::array<long long, 3>> triangles(std::size_t(c.shape(0)));
  const long long* data = c.data();
  for (std::size_t t = 0; t < triangles.size(); ++t) triangles[t] = {data[3 * t], data[3 * t + 1], data[3 * t + 2]};
  return triangles;
}

std::vector<EdgeLengthRow> length_rows_from(const py::handle& lengths) {
  const py::array a = as_array(lengths);
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    refuse("lengths must be an array of 'i j length' rows of numbers, got dtype " + dtype_text(a));
  const auto c = rows_of_3<double>(a, "lengths", "E", "'i j length' rows (two vertex indices and the edge's length)");
  std::vector<EdgeLengthRow> rows(std::size_t(c.shape(0)));
  const double* data = c.data();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    long long index[2];
    for (int col = 0; col < 2; ++col) {
      const double x = data[3 * k + std::size_t(col)];
      // Exactly representable integers only: 2^53 is far beyond any mesh.
      if (!(std::abs(x) < 9007199254740992.0) || x != std::floor(x)) {
        char text[40];
        std::snprintf(text, sizeof text, "%.17g", x);
        refuse("lengths row " + std::to_string(k) + ": the vertex index " + text + " is not an integer");
      }
      index[col] = (long long)x;
    }
    rows[k] = {index[0], index[1], data[3 * k + 2]};
  }
  return rows;
}

py::array_t<double> real_array(std::vector<py::ssize_t> shape) { return py::array_t<double>(shape); }
py::array_t<std::int64_t> index_array(std::vector<py::ssize_t> shape) { return py::array_t<std::int64_t>(shape); }
py::array_t<std::complex<double>> complex_array(std::vector<py::ssize_t> shape) {
  return py::array_t<std::complex<double>>(shape);
}
py::array_t<bool> bool_array(std::vector<py::ssize_t> shape) { return py::array_t<bool>(shape); }

py::array_t<std::int64_t> index_values(const std::vector<Index>& values) {
  auto a = index_array({py::ssize_t(values.size())});
  std::int64_t* out = a.mutable_data();
  for (std::size_t k = 0; k < values.size(); ++k) out[k] = values[k];
  return a;
}

py::array_t<double> real_values(const std::vector<double>& values) {
  auto a = real_array({py::ssize_t(values.size())});
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

py::array_t<double> matrix_array(const Eigen::Matrix3d& m) {
  auto a = real_array({3, 3});
  double* out = a.mutable_data();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[3 * i + j] = m(i, j);
  return a;
}

py::array_t<double> points_array(const std::vector<Vec3>& points) {
  auto a = real_array({py::ssize_t(points.size()), 3});
  double* out = a.mutable_data();
  for (std::size_t k = 0; k < points.size(); ++k)
    for (int c = 0; c < 3; ++c) out[3 * k + std::size_t(c)] = points[k][c];
  return a;
}

py::array_t<double> points_array(const std::vector<Eigen::Vector2d>& points) {
  auto a = real_array({py::ssize_t(points.size()), 2});
  double* out = a.mutable_data();
  for (std::size_t k = 0; k < points.size(); ++k) out[2 * k] = points[k].x(), out[2 * k + 1] = points[k].y();
  return a;
}

py::object record(const py::dict& fields) { return py::module_::import("types").attr("SimpleNamespace")(**fields); }

py::object from_json_text(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

}  // namespace erlangen::python
