// Small 2D geometry for the world and the senses: points, segments, exact ray/segment and
// disc/segment tests. Everything is double precision, metres and radians.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/angles.hpp"

namespace animat::world {

// The world's angles are core's (the (-pi, pi] wrap: core/angles.hpp says why there are two).
using animat::deg_to_rad;
using animat::kPi;
using animat::kTwoPi;
using animat::rad_to_deg;
using animat::wrap_pi;

struct Vec2 {
  double x = 0.0, y = 0.0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::sqrt(dot(a, a)); }
inline Vec2 unit(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

// Distance from point p to segment [a, b].
inline double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  double t = len2 > 0 ? dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * ab));
}

// Rays from one origin o to one segment [a, b]: hit(d) is the distance t >= 0 along the ray
// o + t d (d a unit vector) to the segment, or a negative value when the ray misses it. A ray
// that grazes an endpoint hits; a ray parallel to the segment misses (zero-thickness segments
// are invisible edge-on). The terms without d are computed once (the camera casts many rays
// at each segment); the same operations as computing them per ray, so the same values.
// hit2 casts two rays at once, one in each lane of an SSE2 register: each lane does hit()'s
// arithmetic (the divisions, most of a ray's time, go two at a time).
struct RayFan {
  Vec2 e, ao;
  double te;  // cross(a - o, b - a)
  RayFan(Vec2 o, Vec2 a, Vec2 b) : e(b - a), ao(a - o), te(cross(ao, e)) {}
  double hit(Vec2 d) const {
    const double den = cross(d, e);
    if (den == 0.0) return -1.0;
    return result(den, te / den, cross(ao, d) / den);
  }
  void hit2(Vec2 d1, Vec2 d2, double& h1, double& h2) const {
    typedef double v2d __attribute__((vector_size(16)));
    const v2d dx = {d1.x, d2.x}, dy = {d1.y, d2.y};
    const v2d den = dx * e.y - dy * e.x;  // cross(d, e)
    const v2d t = te / den, u = (ao.x * dy - ao.y * dx) / den;  // u: cross(ao, d) / den
    h1 = den[0] == 0.0 ? -1.0 : result(den[0], t[0], u[0]);
    h2 = den[1] == 0.0 ? -1.0 : result(den[1], t[1], u[1]);
  }

 private:
  static double result(double, double t, double u) { return t < 0.0 || u < 0.0 || u > 1.0 ? -1.0 : t; }
};

// One ray: RayFan(o, a, b).hit(d).
inline double ray_segment(Vec2 o, Vec2 d, Vec2 a, Vec2 b) { return RayFan(o, a, b).hit(d); }

// Whether the open segments [p, q] and [a, b] intersect (proper or touching).
inline bool segments_intersect(Vec2 p, Vec2 q, Vec2 a, Vec2 b) {
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p);
  const double d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](Vec2 s, Vec2 t, Vec2 r) {  // r on segment [s, t], given collinear
    return std::min(s.x, t.x) <= r.x && r.x <= std::max(s.x, t.x) && std::min(s.y, t.y) <= r.y &&
           r.y <= std::max(s.y, t.y);
  };
  if (d1 == 0 && on(p, q, a)) return true;
  if (d2 == 0 && on(p, q, b)) return true;
  if (d3 == 0 && on(a, b, p)) return true;
  if (d4 == 0 && on(a, b, q)) return true;
  return false;
}

}  // namespace animat::world
