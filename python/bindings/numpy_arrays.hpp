#pragma once
// The engine's points and vectors as numpy arrays, and the UAV's own frame: what every part of
// the module hands Python.
#include <pybind11/numpy.h>

#include <cmath>
#include <span>

#include "core/vec2.hpp"

namespace uavca::python {

inline pybind11::array_t<double> vector2(Vec2 v) {
  pybind11::array_t<double> a(2);
  a.mutable_at(0) = v.x;
  a.mutable_at(1) = v.y;
  return a;
}

// (n, 2): one point a row.
inline pybind11::array_t<double> points(std::span<const Vec2> ps) {
  pybind11::array_t<double> a({pybind11::ssize_t(ps.size()), pybind11::ssize_t(2)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    m(pybind11::ssize_t(i), 0) = ps[i].x;
    m(pybind11::ssize_t(i), 1) = ps[i].y;
  }
  return a;
}

// `v` in the frame of a UAV heading `heading_rad` (clockwise from north, x east and y north):
// metres ahead of it, and to its right.
inline Vec2 in_own_frame(double heading_rad, Vec2 v) {
  const double s = std::sin(heading_rad), c = std::cos(heading_rad);
  return {v.x * s + v.y * c, v.x * c - v.y * s};
}

}  // namespace uavca::python
