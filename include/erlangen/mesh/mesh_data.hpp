// Typed per-element containers: VertexData<T>, EdgeData<T>, FaceData<T>, HalfedgeData<T>.
// A container is a plain std::vector sized to one element kind of one mesh; the element kind is
// part of the type so a per-edge array cannot be passed where a per-vertex one is expected.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"

#include <vector>

namespace erlangen {

enum class ElementKind { Vertex, Edge, Face, Halfedge };

template <ElementKind Kind, typename T>
struct ElementData {
  std::vector<T> values;

  ElementData() = default;
  ElementData(const HalfedgeMesh& mesh, const T& initial = T()) : values(count(mesh), initial) {}
  explicit ElementData(std::vector<T> v) : values(std::move(v)) {}

  static Index count(const HalfedgeMesh& mesh) {
    switch (Kind) {
      case ElementKind::Vertex: return mesh.vertex_count();
      case ElementKind::Edge: return mesh.edge_count();
      case ElementKind::Face: return mesh.face_count();
      case ElementKind::Halfedge: return mesh.halfedge_count();
    }
    return 0;
  }
  // True when the container matches the mesh's current element count (after flips/splits a
  // container must be resized by its owner).
  bool fits(const HalfedgeMesh& mesh) const { return Index(values.size()) == count(mesh); }

  T& operator[](Index i) { return values[i]; }
  const T& operator[](Index i) const { return values[i]; }
  Index size() const { return Index(values.size()); }
  auto begin() { return values.begin(); }
  auto end() { return values.end(); }
  auto begin() const { return values.begin(); }
  auto end() const { return values.end(); }
};

template <typename T>
using VertexData = ElementData<ElementKind::Vertex, T>;
template <typename T>
using EdgeData = ElementData<ElementKind::Edge, T>;
template <typename T>
using FaceData = ElementData<ElementKind::Face, T>;
template <typename T>
using HalfedgeData = ElementData<ElementKind::Halfedge, T>;

}  // namespace erlangen
