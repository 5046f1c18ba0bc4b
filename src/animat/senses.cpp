#include "animat/senses.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace animat {

using world::Vec2;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSectorRad = world::kTwoPi / kCameraSectors;

// Ray r of a camera with n rays per sector: angle -5 deg + (r + 0.5) * 10 deg / n.
double ray_angle(int n, int r) { return -0.5 * kSectorRad + (r + 0.5) * (kSectorRad / n); }

std::vector<Vec2> ray_dirs(int n) {
  std::vector<Vec2> d(static_cast<std::size_t>(kCameraSectors * n));
  for (int r = 0; r < kCameraSectors * n; ++r) d[static_cast<std::size_t>(r)] = world::unit(ray_angle(n, r));
  return d;
}

void sectors_from_rays(const std::vector<world::VisualSegment>& segs, int n, const std::vector<double>& t,
                       const std::vector<int>& seg, CameraImage& out) {
  for (int k = 0; k < kCameraSectors; ++k) {
    double best = kInf;
    int which = -1;
    for (int j = 0; j < n; ++j) {
      const auto r = static_cast<std::size_t>(k * n + j);
      if (t[r] < best) best = t[r], which = seg[r];
    }
    out.distance_m[k] = best;
    out.gray[k] = which < 0 ? 0 : segs[static_cast<std::size_t>(which)].gray;
    out.resource[k] = which < 0 ? -1 : segs[static_cast<std::size_t>(which)].resource;
  }
}

// sectors_from_rays for a capture: the same least distance and segment per sector, for the
// shipped cameras' N rays per sector without the loop over a run-time count. N = 1 (Prox's): the
// ray itself. N = 8 (the map's), on SSE2, two rays at a time: the least distance by minpd (exact;
// no distance is NaN, and which of two zeros it returns does not matter), then the first ray
// equal to it, which is the ray the scalar loop's strict < keeps, and its distance.
template <int N>
void sectors_of_capture(const std::vector<world::VisualSegment>& segs, const std::vector<double>& t,
                        const std::vector<int>& seg, CameraImage& out) {
  for (int k = 0; k < kCameraSectors; ++k) {
    const double* tk = t.data() + static_cast<std::size_t>(k * N);
    int j = 0;
    if constexpr (N > 1) {
      __m128d m2 = _mm_min_pd(_mm_loadu_pd(tk), _mm_loadu_pd(tk + 2));
      m2 = _mm_min_pd(m2, _mm_min_pd(_mm_loadu_pd(tk + 4), _mm_loadu_pd(tk + 6)));
      const __m128d mm = _mm_min_pd(m2, _mm_unpackhi_pd(m2, m2));
      const __m128d m = _mm_unpacklo_pd(mm, mm);
      const int lo = _mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(tk), m)) |
                     _mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(tk + 2), m)) << 2;
      const int hi = _mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(tk + 4), m)) |
                     _mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(tk + 6), m)) << 2;
      j = __builtin_ctz(lo | hi << 4);  // the first ray at the least distance (one of the 8 is)
    }
    if (!(tk[j] < kInf)) {  // no ray of the sector hit (all at infinity; j = 0 then)
      out.distance_m[k] = kInf, out.gray[k] = 0, out.resource[k] = -1;
      continue;
    }
    const auto& sg = segs[static_cast<std::size_t>(seg[static_cast<std::size_t>(k * N + j)])];
    out.distance_m[k] = tk[j], out.gray[k] = sg.gray, out.resource[k] = sg.resource;
  }
}

void sectors_of_capture(const std::vector<world::VisualSegment>& segs, int n, const std::vector<double>& t,
                        const std::vector<int>& seg, CameraImage& out) {
  if (n == 1) return sectors_of_capture<1>(segs, t, seg, out);
#if defined(__SSE2__)
  if (n == 8) return sectors_of_capture<8>(segs, t, seg, out);
#endif
  sectors_from_rays(segs, n, t, seg, out);
}

// atan2 to within 1.2e-5 rad (Abramowitz & Stegun 4.4.49 on [0, 1], folded to the four
// quadrants): the camera's candidate rays only (they are 0.022 rad apart), never a result.
double coarse_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double lo = std::min(ax, ay), hi = std::max(ax, ay);
  if (hi == 0.0) return 0.0;
  const double q = lo / hi, q2 = q * q;
  double a = q * (0.9998660 + q2 * (-0.3302995 + q2 * (0.1801410 + q2 * (-0.0851330 + q2 * 0.0208351))));
  if (ay > ax) a = 0.5 * world::kPi - a;
  if (x < 0) a = world::kPi - a;
  return y < 0 ? -a : a;
}

// An angle in (-4 pi, 4 pi) into [0, 2 pi) (the candidates' angles; no fmod).
double wrap_2pi_near(double a) {
  if (a < 0) a += world::kTwoPi;
  if (a < 0) a += world::kTwoPi;
  if (a >= world::kTwoPi) a -= world::kTwoPi;
  if (a >= world::kTwoPi) a -= world::kTwoPi;
  return a;
}

// Whether two points have the same bits (== would take -0 for +0).
bool same_bits(Vec2 a, Vec2 b) {
  return std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
         std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y);
}

// Whether two lists of segments have the same bits (VisualSegment has no padding).
static_assert(sizeof(world::VisualSegment) == 4 * sizeof(double) + 2 * sizeof(int));
bool same_bits(const std::vector<world::VisualSegment>& a, const std::vector<world::VisualSegment>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0);
}

// Whether `ends` holds the walls' end points, a then b of each, with the same bits.
bool same_ends(const std::vector<world::Wall>& walls, const std::vector<Vec2>& ends) {
  if (ends.size() != 2 * walls.size()) return false;
  for (std::size_t i = 0; i < walls.size(); ++i)
    if (!same_bits(walls[i].a, ends[2 * i]) || !same_bits(walls[i].b, ends[2 * i + 1])) return false;
  return true;
}

// Sorts (distance, index) pairs by distance: few moves when they are nearly sorted already.
void insertion_sort(std::vector<std::pair<double, int>>& v) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    const auto x = v[i];
    std::size_t j = i;
    for (; j > 0 && x.first < v[j - 1].first; --j) v[j] = v[j - 1];
    v[j] = x;
  }
}

}  // namespace

Camera::Camera(int rays_per_sector)
    : n_(rays_per_sector < 1 ? 1 : rays_per_sector),
      per_ray_(n_ / kSectorRad),
      a0_(ray_angle(n_, 0)),
      dirs_(ray_dirs(n_)),
      t_(dirs_.size()),
      seg_(dirs_.size()) {}

double Camera::ray_angle_rad(int r) const { return ray_angle(n_, r); }

// Nearest segments first: a ray whose nearest hit so far is closer than a segment's nearest
// point cannot hit that segment nearer, so most rays skip the far segments behind the near
// ones. The result does not depend on the order: a ray keeps the least distance, and among
// equal distances the lowest segment index, as the index-order loop with a strict < does. So
// the order of the last capture is re-sorted (insertion sort: the animat moves 2 cm a tick, and
// the order barely changes) instead of sorting from scratch; any order gives the same image.
void Camera::order_segments(const std::vector<world::VisualSegment>& segs, Vec2 p) {
  const std::size_t n = segs.size();
  if (last_order_.size() != n) {  // first capture, or the segments changed: index order
    last_order_.resize(n);
    for (std::size_t s = 0; s < n; ++s) last_order_[s] = static_cast<int>(s);
  }
  order_.clear();
  edge_on_.clear();
  for (const int si : last_order_) {
    const auto& sg = segs[static_cast<std::size_t>(si)];
    if (world::cross(sg.a - p, sg.b - p) == 0.0) {  // edge-on: no ray hits it
      edge_on_.push_back(si);
      continue;
    }
    order_.push_back({world::point_segment_distance(p, sg.a, sg.b), si});
  }
  insertion_sort(order_);
  std::size_t k = 0;
  for (const auto& o : order_) last_order_[k++] = o.second;
  for (const int si : edge_on_) last_order_[k++] = si;
}

void Camera::clear_rays() {
  std::fill(t_.begin(), t_.end(), kInf);
  std::fill(seg_.begin(), seg_.end(), -1);
}

// The rays of this camera that can hit segment si (nearest point at `dist`, spanning the arc
// `sweep` counter-clockwise from `start`, both from the segment's ends' coarse angles), cast
// exactly.
inline void Camera::cast_segment(int si, double dist, double start, double sweep, const world::RayFan& fan) {
  const int R = static_cast<int>(dirs_.size());
  const double a0 = a0_;
  double* t = t_.data();  // (local pointers: the stores below do not make them reload)
  int* seg = seg_.data();
  const Vec2* dirs = dirs_.data();
  const double s0 = wrap_2pi_near(start - a0);
  // Candidate rays, widened by two on each side (one for the angles' error, far below a ray's
  // spacing, one for rounding: the angles in rays by a product with 1 / spacing, within an ulp
  // of the quotient); the exact test below decides, so any superset of the rays that hit gives
  // the same image. s0 * per_ray_ >= 0, so the casts are floor.
  const double f = s0 * per_ray_, l = (s0 + sweep) * per_ray_;
  const int first = static_cast<int>(f) + (static_cast<int>(f) < f) - 2;  // ceil - 2
  const int last = static_cast<int>(l) + 2;                               // floor + 2
  // No computed hit on this segment is below `bound` (1 um under its nearest point: far
  // more than the rounding of either distance in an arena of metres).
  const double bound = dist - 1e-6;
  // Ray indices wrap around the circle (-2 <= first < 2R); a range wider than it, each ray once.
  const int count = std::min(last - first + 1, R);
  const world::RayFan rays = fan;  // (a local copy: the stores into t do not make its terms reload)
  auto keep = [&](int r, double h) {
    if (h >= 0.0 && (h < t[r] || (h == t[r] && si < seg[r]))) t[r] = h, seg[r] = si;
  };
  // Rays r .. end - 1, two at a time (RayFan::hit2, whose lanes compute what hit() does, so
  // which rays go in a pair does not matter); each ray's nearest hit depends on that ray alone.
  auto cast = [&](int r, int end) {
    for (; r + 1 < end; r += 2) {
      const bool skip1 = t[r] < bound, skip2 = t[r + 1] < bound;
      if (skip1 && skip2) continue;
      double h1, h2;
      rays.hit2(dirs[r], dirs[r + 1], h1, h2);
      if (!skip1) keep(r, h1);
      if (!skip2) keep(r + 1, h2);
    }
    if (r < end && !(t[r] < bound)) keep(r, rays.hit(dirs[r]));
  };
  // The range in at most two pieces without a wrap: from `first` to the circle's end, then on from 0.
  const int r0 = first < 0 ? first + R : first >= R ? first - R : first;
  const int end0 = std::min(R, r0 + count);
  cast(r0, end0);
  cast(0, count - (end0 - r0));
}

void Camera::capture_all(const std::vector<world::VisualSegment>& segs, Vec2 p, Camera* const* cams,
                         CameraImage* const* outs, int count) {
  Camera& lead = *cams[0];
  lead.order_segments(segs, p);
  for (int c = 0; c < count; ++c) cams[c]->clear_rays();
  for (const auto& [dist, si] : lead.order_) {
    const Vec2 a = segs[static_cast<std::size_t>(si)].a, b = segs[static_cast<std::size_t>(si)].b;
    const Vec2 da = a - p, db = b - p;
    const double c = world::cross(da, db);
    const double pa = coarse_atan2(da.y, da.x), pb = coarse_atan2(db.y, db.x);
    // The arc the segment spans, counter-clockwise from `start`, is less than pi wide.
    const double start = c > 0 ? pa : pb;
    const double sweep = wrap_2pi_near(c > 0 ? pb - pa : pa - pb);
    const world::RayFan fan(p, a, b);
    for (int k = 0; k < count; ++k) cams[k]->cast_segment(si, dist, start, sweep, fan);
  }
  for (int c = 0; c < count; ++c) sectors_of_capture(segs, cams[c]->n_, cams[c]->t_, cams[c]->seg_, *outs[c]);
}

void Camera::capture(const std::vector<world::VisualSegment>& segs, Vec2 p, CameraImage& out) {
  Camera* cams[] = {this};
  CameraImage* outs[] = {&out};
  capture_all(segs, p, cams, outs, 1);
}

void Camera::capture_both(const std::vector<world::VisualSegment>& segs, Vec2 p, Camera& a, CameraImage& image_a,
                          Camera& b, CameraImage& image_b) {
  Camera* cams[] = {&a, &b};
  CameraImage* outs[] = {&image_a, &image_b};
  capture_all(segs, p, cams, outs, 2);
}

void camera_brute_force(const std::vector<world::VisualSegment>& segs, Vec2 p, int n, CameraImage& out) {
  const auto dirs = ray_dirs(n);
  std::vector<double> t(dirs.size(), kInf);
  std::vector<int> seg(dirs.size(), -1);
  for (std::size_t r = 0; r < dirs.size(); ++r)
    for (std::size_t s = 0; s < segs.size(); ++s) {
      const double h = world::ray_segment(p, dirs[r], segs[s].a, segs[s].b);
      if (h >= 0.0 && h < t[r]) t[r] = h, seg[r] = static_cast<int>(s);
    }
  sectors_from_rays(segs, n, t, seg, out);
}

void compute_prox(const std::array<double, kCameraSectors>& gray, int full_sectors, Perception& out) {
  for (int type = 0; type < kResourceTypes; ++type) {
    const double g = world::resource_gray(static_cast<ResourceType>(type));
    // px[3 + k] for sector k, with the ring's 3 sectors either side copied around its ends, so
    // that the window of sector k is px[k .. k + 6] without a modulo.
    std::array<bool, kCameraSectors + 6> px{};
    bool seen = false;
    for (int k = 0; k < kCameraSectors; ++k) px[3 + k] = gray[k] == g, seen = seen || px[3 + k];
    if (!seen) {  // the usual case: no sector shows this type, every window is empty
      out.prox[type].fill(0.0);
      out.mprox[type] = 0.0;
      continue;
    }
    for (int j = 0; j < 3; ++j) px[j] = px[kCameraSectors + j], px[kCameraSectors + 3 + j] = px[3 + j];
    double m = 0.0;
    for (int k = 0; k < kCameraSectors; ++k) {
      int best = 0, run = 0;
      for (int w = 0; w < 7; ++w) {
        run = px[k + w] ? run + 1 : 0;
        best = std::max(best, run);
      }
      out.prox[type][k] = std::min(1.0, best / static_cast<double>(full_sectors));
      m = std::max(m, out.prox[type][k]);
    }
    out.mprox[type] = m;
  }
}

double cast_walls(const std::vector<world::Wall>& walls, Vec2 o, double angle_rad, double range_m) {
  const Vec2 d = world::unit(angle_rad);
  double best = range_m;
  for (const auto& w : walls) {
    const double t = world::ray_segment(o, d, w.a, w.b);
    if (t >= 0.0 && t < best) best = t;
  }
  return best;
}

namespace {

// Distance from o to the nearest point of wall w inside the cone about unit axis u of half
// angle with sine sa and cosine ca; infinity when the wall is outside the cone.
double cone_distance(const world::Wall& w, Vec2 o, Vec2 u, double sa, double ca) {
  // Endpoints in the sonar's frame (x along the axis).
  const Vec2 qa = w.a - o, qb = w.b - o;
  const Vec2 a{world::dot(qa, u), world::cross(u, qa)}, b{world::dot(qb, u), world::cross(u, qb)};
  // Clip [a, b] to the cone: sa x - ca y >= 0 and sa x + ca y >= 0.
  double t0 = 0.0, t1 = 1.0;
  for (const double sign : {-1.0, 1.0}) {
    const double fa = sa * a.x + sign * ca * a.y, fb = sa * b.x + sign * ca * b.y;
    if (fa < 0 && fb < 0) return kInf;
    if (fa < 0) t0 = std::max(t0, fa / (fa - fb));
    if (fb < 0) t1 = std::min(t1, fa / (fa - fb));
  }
  if (t0 > t1) return kInf;
  const Vec2 p0 = a + t0 * (b - a), p1 = a + t1 * (b - a);
  return world::point_segment_distance({0, 0}, p0, p1);
}

}  // namespace

double cast_cone(const std::vector<world::Wall>& walls, Vec2 o, double axis_rad, double half_angle_rad, double range_m) {
  if (half_angle_rad <= 0.0) return cast_walls(walls, o, axis_rad, range_m);
  const Vec2 u = world::unit(axis_rad);
  const double sa = std::sin(half_angle_rad), ca = std::cos(half_angle_rad);
  double best = range_m;
  for (const auto& w : walls) best = std::min(best, cone_distance(w, o, u, sa, ca));
  return best;
}

Senses::Senses(const world::Scene& scene) : Senses(scene, scene.seed) {}

Senses::Senses(const world::Scene& scene, std::uint64_t seed)
    : noise_params_(scene.noise),
      sensor_params_(scene.sensors),
      noise_(scene.noise.enabled),
      camera_(scene.sensors.camera_rays_per_sector),
      prox_camera_(scene.sensors.prox_rays_per_sector),
      sonar_rng_(seed, "sonar"),
      odometry_rng_(seed, "odometry"),
      compass_rng_(seed, "compass"),
      sonar_half_angle_rad_(scene.sensors.sonar_cone_half_angle_rad),
      sonar_sin_(std::sin(sonar_half_angle_rad_)),
      sonar_cos_(std::cos(sonar_half_angle_rad_)) {}

// The walls within range, nearest first, with the distance to their nearest point. The walls are
// taken in the last read's order and re-sorted by insertion (the animat moves 2 cm a tick); the
// order among equal distances does not matter, since each sonar takes the least distance.
// At the last read's place, with the same walls and range, the list is the last read's (the
// distances are the same, and re-sorting a sorted list moves nothing): kept as it is.
void Senses::sort_walls(const std::vector<world::Wall>& walls, Vec2 p, double range_m) {
  const bool walls_same = walls_valid_ && same_ends(walls, walls_ends_);
  if (walls_same && same_bits(p, walls_place_) &&
      std::bit_cast<std::uint64_t>(range_m) == std::bit_cast<std::uint64_t>(walls_range_))
    return;
  if (!walls_same) {
    walls_ends_.clear();
    for (const auto& w : walls) walls_ends_.push_back(w.a), walls_ends_.push_back(w.b);
  }
  walls_place_ = p, walls_range_ = range_m, walls_valid_ = true;
  if (wall_order_.size() != walls.size()) {
    wall_order_.resize(walls.size());
    for (std::size_t i = 0; i < walls.size(); ++i) wall_order_[i] = static_cast<int>(i);
  }
  walls_near_.clear();
  walls_far_.clear();
  for (const int i : wall_order_) {
    const auto& w = walls[static_cast<std::size_t>(i)];
    const double d = world::point_segment_distance(p, w.a, w.b);
    if (d - 1e-6 <= range_m)
      walls_near_.push_back({d, i});
    else
      walls_far_.push_back(i);
  }
  insertion_sort(walls_near_);
  std::size_t k = 0;
  for (const auto& wn : walls_near_) wall_order_[k++] = wn.second;
  for (const int i : walls_far_) wall_order_[k++] = i;
}

// cast_cone over the sorted walls, stopping at the first wall whose nearest point is beyond
// the nearest echo so far (1 um of slack for rounding): the same minimum, bit for bit.
double Senses::sonar_truth(const std::vector<world::Wall>& walls, Vec2 p, double axis_rad, double range_m) const {
  if (!(sonar_half_angle_rad_ > 0.0)) return cast_cone(walls, p, axis_rad, sonar_half_angle_rad_, range_m);
  const Vec2 u = world::unit(axis_rad);
  double best = range_m;
  for (const auto& [d, i] : walls_near_) {
    if (d - 1e-6 > best) break;
    best = std::min(best, cone_distance(walls[static_cast<std::size_t>(i)], p, u, sonar_sin_, sonar_cos_));
  }
  return best;
}

void Senses::read(const world::World& w, Perception& out) {
  const world::Pose pose = w.pose();
  const Vec2 p{pose.x_m, pose.y_m};
  out.t_s = w.time_s();

  // The camera is world-stabilised: its images depend on the place and the segments only. The
  // animat stands still in ~40 % of exp1's ticks (it turns in place, or reloads), and there the
  // last read's images are this read's: cast only when the place or a segment changed, bit for bit.
  const auto& segs = w.visual_segments();
  const bool segs_same = image_valid_ && same_bits(segs, image_segments_);
  if (!segs_same || !same_bits(p, image_place_)) {
    if (!segs_same) image_segments_ = segs;
    Camera::capture_both(segs, p, camera_, image_, prox_camera_, prox_image_);
    image_place_ = p, image_valid_ = true;
  }
  for (int k = 0; k < kCameraSectors; ++k) out.camera_gray[k] = image_.gray[k];
  std::array<double, kCameraSectors> prox_gray;
  for (int k = 0; k < kCameraSectors; ++k) prox_gray[k] = prox_image_.gray[k];
  if (prox_valid_ && prox_gray == prox_gray_) {  // the same grays (small integers): the same Prox
    out.prox = prox_, out.mprox = mprox_;
  } else {
    compute_prox(prox_gray, sensor_params_.prox_full_sectors, out);
    prox_gray_ = prox_gray, prox_ = out.prox, mprox_ = out.mprox, prox_valid_ = true;
  }
  for (int type = 0; type < kResourceTypes; ++type)
    out.usable[type] = w.usable_resource(static_cast<ResourceType>(type)) >= 0;

  const double range = sensor_params_.sonar_range_m;
  sort_walls(w.walls(), p, range);
  for (int i = 0; i < kSonars; ++i) {
    double dir = pose.heading_rad + i * (world::kTwoPi / kSonars);
    double dist_err = 0.0;
    if (noise_) {
      dir += sonar_rng_.symmetric(noise_params_.sonar_direction_rad);
      dist_err = sonar_rng_.symmetric(noise_params_.sonar_distance_m);
    }
    const double truth = sonar_truth(w.walls(), p, dir, range);
    const double m = truth >= range ? range : std::clamp(truth + dist_err, 0.0, range);
    out.sonar_m[i] = m;
    sonar_rays_[i] = {p, world::wrap_pi(dir), truth, m};
  }

  const double d = w.distance_travelled_m() - last_distance_m_;
  last_distance_m_ = w.distance_travelled_m();
  out.odometry_distance_m = noise_ ? d * (1.0 + odometry_rng_.symmetric(noise_params_.odometry_fraction)) : d;
  out.compass_heading_rad =
      world::wrap_pi(noise_ ? pose.heading_rad + compass_rng_.symmetric(noise_params_.compass_rad) : pose.heading_rad);
}

}  // namespace animat
