// NumPy arrays in and out of the binding: the checks on V, F and the lengths (shapes and dtypes,
// with messages that say what was expected), and arrays made from the library's vectors.
#pragma once

#include "erlangen/io/edge_lengths.hpp"
#include "erlangen/mesh/polygon_soup.hpp"

// Every translation unit sees the same type casters (STL containers, complex numbers).
#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>

#include <array>
#include <complex>
#include <string>
#include <vector>

namespace erlangen::python {

namespace py = pybind11;

// Raised as erlangen.InputError (a ValueError) by the module's exception translator.
[[noreturn]] void refuse(const std::string& message);

// V as positions: an n x 3 array of real numbers (any float or integer dtype, any order).
std::vector<Vec3> positions_from(const py::handle& V);
// F as triangles: an m x 3 array of integers (int32, int64, ... in any order); not range-checked.
std::vector<std::array<long long, 3>> triangles_from(const py::handle& F);
// lengths as rows "i j length": an E x 3 array of real numbers whose first two columns are integers.
std::vector<EdgeLengthRow> length_rows_from(const py::handle& lengths);

// Arrays of the given shape, C-ordered, filled by the caller through data().
py::array_t<double> real_array(std::vector<py::ssize_t> shape);
py::array_t<std::int64_t> index_array(std::vector<py::ssize_t> shape);
py::array_t<std::complex<double>> complex_array(std::vector<py::ssize_t> shape);
py::array_t<bool> bool_array(std::vector<py::ssize_t> shape);

py::array_t<std::int64_t> index_values(const std::vector<Index>& values);
py::array_t<double> real_values(const std::vector<double>& values);
py::array_t<double> matrix_array(const Eigen::Matrix3d& m);                    // 3 x 3
py::array_t<double> points_array(const std::vector<Vec3>& points);             // n x 3
py::array_t<double> points_array(const std::vector<Eigen::Vector2d>& points);  // n x 2

// types.SimpleNamespace(**fields): the module's small records (group, domain, atlas, ...).
py::object record(const py::dict& fields);
// The Python value of a JSON document (json.loads of its text).
py::object from_json_text(const std::string& text);

}  // namespace erlangen::python
