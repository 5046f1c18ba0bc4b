// Topological map: storage, matching, relaxation, grid, file format. Design note in map.hpp.
#include "nav/map.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/angles.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/exp.hpp"
#include "core/json_error.hpp"
#include "nav/internal.hpp"

namespace animat::nav {

namespace {
constexpr double kSonarStepRad = kTwoPi / kSonars;
constexpr const char* kFormatName = "animat-navmap";
}  // namespace

int TopoMap::add_node(const Node& n) {
  nodes_.push_back(n);
  adj_.emplace_back();
  const int i = size() - 1;
  pending_.push_back(i);
  if (pending_.size() > 32) {
    rebuild_grid();
  } else {
    rebuild_all_grid();
  }
  relaxed_ = false;
  return i;
}

bool TopoMap::linked(int a, int b) const {
  for (const auto& [j, l] : adj_[static_cast<std::size_t>(a)])
    if (j == b) return true;
  return false;
}

void TopoMap::add_link(int a, int b, double dx_m, double dy_m) {
  if (a == b || linked(a, b)) return;
  const int l = static_cast<int>(links_.size());
  links_.push_back({a, b, dx_m, dy_m});
  relaxed_ = false;
  adj_[static_cast<std::size_t>(a)].push_back({b, l});
  adj_[static_cast<std::size_t>(b)].push_back({a, l});
}

namespace {
// The two sonars either side of allocentric direction dir_rad, and the fraction of the 45 deg
// step from the first to it.
struct SonarPair {
  double r0, r1, w;
};
static_assert((kSonars & (kSonars - 1)) == 0, "sonar_pair and match wrap the sonar index with a mask");
SonarPair sonar_pair(const SonarView& v, double dir_rad) {
  double f = fmod_two_pi(dir_rad - v.heading_rad);
  if (f < 0) f += kTwoPi;
  f /= kSonarStepRad;  // fractional sonar index in [0, 8] (8 when f + 2 pi rounds to 2 pi)
  // f >= 0 (or -0): its truncation is its floor, and the index's modulo is a mask. The + 0.0
  // turns f - t's -0 (at f = -0) into the +0 that f - floor(f) gives there.
  const int t = static_cast<int>(f), k0 = t & (kSonars - 1), k1 = (k0 + 1) & (kSonars - 1);
  return {v.range_m[static_cast<std::size_t>(k0)], v.range_m[static_cast<std::size_t>(k1)], (f - t) + 0.0};
}
}  // namespace

double SonarView::at(double dir_rad) const {
  const SonarPair s = sonar_pair(*this, dir_rad);
  return (1.0 - s.w) * s.r0 + s.w * s.r1;
}

std::array<double, kCameraSectors> SonarView::at_sectors() const {
  std::array<double, kCameraSectors> out;
  for (std::size_t k = 0; k < kCameraSectors; ++k) out[k] = at(static_cast<double>(k) * detail::kSectorRad);
  return out;
}

double SonarView::min_at(double dir_rad) const {
  const SonarPair s = sonar_pair(*this, dir_rad);
  return std::min(s.r0, s.r1);
}

double SonarView::chord_at(double dir_rad) const {
  const SonarPair s = sonar_pair(*this, dir_rad);
  // The ray at angle phi = w * step from the first beam meets the line through the echoes
  // (r0 at angle 0, r1 at angle step) at r0 r1 sin(step) / (r0 sin(phi) + r1 sin(step - phi)).
  const double phi = s.w * kSonarStepRad;
  const double den = s.r0 * std::sin(phi) + s.r1 * std::sin(kSonarStepRad - phi);
  return den > 0.0 ? s.r0 * s.r1 * std::sin(kSonarStepRad) / den : std::min(s.r0, s.r1);
}

Match TopoMap::match(const NavParams& p, int i, const std::array<double, kCameraSectors>& gray,
                     const std::array<double, kSonars>& sonar_m, double heading_rad) const {
  const Node& n = nodes_[static_cast<std::size_t>(i)];
  double cam = 0.0;
#pragma GCC unroll 36  // no loop counter between the 36 additions (their order is kept)
  for (std::size_t k = 0; k < kCameraSectors; ++k) cam += std::abs(gray[k] - n.gray[k]);
  cam /= 255.0 * kCameraSectors;
  // Every current sonar k sits at the same fractional offset f0 + k in the node's sonar ring
  // (the index and the fraction as in sonar_pair).
  double f0 = fmod_two_pi(heading_rad - n.sonar_heading_rad);
  if (f0 < 0) f0 += kTwoPi;
  f0 /= kSonarStepRad;
  const int t0 = static_cast<int>(f0), k0 = t0 & (kSonars - 1);
  const double w = (f0 - t0) + 0.0;
  double son = 0.0;
  for (int k = 0; k < kSonars; ++k) {
    const auto a = static_cast<std::size_t>((k0 + k) & (kSonars - 1)), b = static_cast<std::size_t>((k0 + k + 1) & (kSonars - 1));
    const double e = sonar_m[static_cast<std::size_t>(k)] - ((1.0 - w) * n.sonar_m[a] + w * n.sonar_m[b]);
    // Interpolating across 45 deg is unreliable where the two readings differ: widen sigma.
    const double spread = p.match_sonar_interp_gain * std::min(w, 1.0 - w) * std::abs(n.sonar_m[a] - n.sonar_m[b]);
    son += e * e / (p.match_sonar_sigma_m * p.match_sonar_sigma_m + spread * spread);
  }
  Match m;
  const double zc = cam / p.match_camera_sigma;
  m.q = zc * zc + son / kSonars;
  m.likelihood = exp_kernel(-0.5 * m.q);
  return m;
}

bool TopoMap::relax(const NavParams& p) {
  if (p.relax_rate <= 0.0 || nodes_.size() < 2 || relaxed_) return false;
  // Jacobi sweeps: every new position from the old ones; a sweep whose largest move is below
  // 1 um is not applied (converged), so that positions only change when they really move.
  bool moved = false;
  relax_x_.resize(nodes_.size());
  relax_y_.resize(nodes_.size());
  for (int sweep = 0; sweep < p.relax_sweeps_per_update; ++sweep) {
    double biggest = 0.0;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      relax_x_[i] = nodes_[i].x_m, relax_y_[i] = nodes_[i].y_m;
      const auto& adj = adj_[i];
      if (i == 0 || adj.empty()) continue;  // node 0 pinned: it defines the frame
      double sx = 0.0, sy = 0.0;
      for (const auto& [j, l] : adj) {
        const Link& lk = links_[static_cast<std::size_t>(l)];
        const Node& o = nodes_[static_cast<std::size_t>(j)];
        // Link displacement is a -> b: pos_b = pos_a + d.
        const double sgn = (lk.b == static_cast<int>(i)) ? 1.0 : -1.0;
        sx += o.x_m + sgn * lk.dx_m;
        sy += o.y_m + sgn * lk.dy_m;
      }
      const double inv = 1.0 / static_cast<double>(adj.size());
      const double dx = p.relax_rate * (sx * inv - nodes_[i].x_m), dy = p.relax_rate * (sy * inv - nodes_[i].y_m);
      relax_x_[i] += dx, relax_y_[i] += dy;
      biggest = std::max({biggest, std::abs(dx), std::abs(dy)});
    }
    if (biggest < 1e-6) {
      relaxed_ = true;  // converged: nothing to do until a node or a link is added
      break;
    }
    for (std::size_t i = 0; i < nodes_.size(); ++i) nodes_[i].x_m = relax_x_[i], nodes_[i].y_m = relax_y_[i];
    moved = true;
  }
  if (moved) rebuild_grid();
  return moved;
}

namespace {
// The cells over the nodes' bounding box (nodes not empty), shared by the two grids.
struct GridBox {
  double x0, y0;
  int nx, ny;
};
GridBox grid_box(const std::vector<Node>& nodes, double cell_m) {
  double x0 = nodes[0].x_m, x1 = x0, y0 = nodes[0].y_m, y1 = y0;
  for (const Node& n : nodes) {
    x0 = std::min(x0, n.x_m), x1 = std::max(x1, n.x_m);
    y0 = std::min(y0, n.y_m), y1 = std::max(y1, n.y_m);
  }
  return {x0, y0, static_cast<int>((x1 - x0) / cell_m) + 1, static_cast<int>((y1 - y0) / cell_m) + 1};
}
}  // namespace

void TopoMap::rebuild_grid() {
  pending_.clear();
  if (nodes_.empty()) {
    gnx_ = gny_ = 0;
    return;
  }
  const GridBox b = grid_box(nodes_, cell_m_);
  gx0_ = b.x0, gy0_ = b.y0, gnx_ = b.nx, gny_ = b.ny;
  const std::size_t cells = static_cast<std::size_t>(gnx_) * static_cast<std::size_t>(gny_);
  grid_start_.assign(cells + 1, 0);
  std::vector<int> cell_of(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const int cx = std::min(gnx_ - 1, static_cast<int>((nodes_[i].x_m - gx0_) / cell_m_));
    const int cy = std::min(gny_ - 1, static_cast<int>((nodes_[i].y_m - gy0_) / cell_m_));
    cell_of[i] = cy * gnx_ + cx;
    ++grid_start_[static_cast<std::size_t>(cell_of[i]) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) grid_start_[c + 1] += grid_start_[c];
  grid_items_.assign(nodes_.size(), 0);
  std::vector<int> fill(grid_start_.begin(), grid_start_.end() - 1);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    grid_items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of[i])]++)] = static_cast<int>(i);
  rebuild_all_grid();
}

void TopoMap::rebuild_all_grid() {
  ++geometry_version_;
  if (nodes_.empty()) {
    anx_ = any_ = 0;
    return;
  }
  const GridBox b = grid_box(nodes_, cell_m_);
  ax0_ = b.x0, ay0_ = b.y0, anx_ = b.nx, any_ = b.ny;
  const std::size_t cells = static_cast<std::size_t>(anx_) * static_cast<std::size_t>(any_);
  all_start_.assign(cells + 1, 0);
  const double inv_cell = 1.0 / cell_m_;
  auto cell_of = [&](const Node& n) {
    const int cx = std::min(anx_ - 1, static_cast<int>((n.x_m - ax0_) * inv_cell));
    const int cy = std::min(any_ - 1, static_cast<int>((n.y_m - ay0_) * inv_cell));
    return static_cast<std::size_t>(cy * anx_ + cx);
  };
  for (const Node& n : nodes_) ++all_start_[cell_of(n) + 1];
  for (std::size_t c = 0; c < cells; ++c) all_start_[c + 1] += all_start_[c];
  all_xy_.resize(nodes_.size());
  std::vector<int> fill(all_start_.begin(), all_start_.end() - 1);
  for (const Node& n : nodes_) all_xy_[static_cast<std::size_t>(fill[cell_of(n)]++)] = {n.x_m, n.y_m};
}

template <class F>
bool TopoMap::scan_all(double x_m, double y_m, double r_m, F&& f) const {
  // The cell range is widened by 1 um so that a node whose rounded squared distance passes the
  // test cannot sit just outside it: the answer is the test's alone, not the grid's. Cells are
  // found with the same product as in rebuild_all_grid (no division).
  const double r = r_m + 1e-6, inv_cell = 1.0 / cell_m_;
  if (anx_ == 0 || x_m + r < ax0_ || y_m + r < ay0_) return false;
  const int cx0 = std::max(0, static_cast<int>((x_m - r - ax0_) * inv_cell));
  const int cy0 = std::max(0, static_cast<int>((y_m - r - ay0_) * inv_cell));
  const int cx1 = std::min(anx_ - 1, static_cast<int>((x_m + r - ax0_) * inv_cell));
  const int cy1 = std::min(any_ - 1, static_cast<int>((y_m + r - ay0_) * inv_cell));
  if (cx0 > cx1) return false;  // beyond the grid's last column (a row's start would be past it)
  for (int cy = cy0; cy <= cy1; ++cy) {
    const auto row = static_cast<std::size_t>(cy * anx_);
    const auto k0 = static_cast<std::size_t>(all_start_[row + static_cast<std::size_t>(cx0)]);
    const auto k1 = static_cast<std::size_t>(all_start_[row + static_cast<std::size_t>(cx1) + 1]);
    for (std::size_t k = k0; k < k1; ++k) {  // the row's cells cx0..cx1 are contiguous
      const double dx = all_xy_[k][0] - x_m, dy = all_xy_[k][1] - y_m;
      if (f(dx * dx + dy * dy, all_xy_[k])) return true;
    }
  }
  return false;
}

bool TopoMap::any_within(double x_m, double y_m, double r_m) const {
  const double r2 = r_m * r_m;
  return scan_all(x_m, y_m, r_m, [r2](double d2, const std::array<double, 2>&) { return d2 <= r2; });
}

double TopoMap::nearest_distance(double x_m, double y_m, double cap_m) const {
  std::array<double, 2> at{};
  return std::sqrt(nearest_d2(x_m, y_m, cap_m, at));
}

double TopoMap::nearest_d2(double x_m, double y_m, double cap_m, std::array<double, 2>& at) const {
  double best2 = cap_m * cap_m;
  scan_all(x_m, y_m, cap_m, [&](double d2, const std::array<double, 2>& xy) {
    if (d2 < best2) best2 = d2, at = xy;  // std::min(best2, d2) as before, and where
    return false;
  });
  return best2;
}

// ---- File format ------------------------------------------------------------------------------

std::string TopoMap::to_json_text(const MapOrigin& origin) const {
  using nlohmann::json;
  json j;
  j["format"] = kFormatName;
  j["version"] = kMapFormatVersion;
  j["scene"] = {{"name", origin.scene}, {"layout", origin.layout}};
  json nodes = json::array();
  for (const Node& n : nodes_) {
    nodes.push_back({{"gray", n.gray},
                     {"sonar_m", n.sonar_m},
                     {"sonar_heading_rad", n.sonar_heading_rad},
                     {"x_m", n.x_m},
                     {"y_m", n.y_m},
                     {"assoc", n.assoc},
                     {"frontier", n.frontier}});
  }
  j["nodes"] = std::move(nodes);
  json links = json::array();
  for (const Link& l : links_) links.push_back({{"a", l.a}, {"b", l.b}, {"dx_m", l.dx_m}, {"dy_m", l.dy_m}});
  j["links"] = std::move(links);
  json visited = json::array();
  for (const auto& c : visited_.marked_cells()) visited.push_back({c[0], c[1]});
  j["visited"] = std::move(visited);
  return j.dump() + "\n";
}

void TopoMap::save(const std::string& path, const MapOrigin& origin) const {
  AtomicFile f(path);
  f.write(to_json_text(origin));
  f.commit();
}

namespace {

using nlohmann::json;

struct Reader {
  std::string where;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(where + ": " + key, what);
  }
  const json& field(const json& obj, const std::string& path, const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(path.empty() ? key : path + "." + key, "missing required key");
    return *it;
  }
  void only_keys(const json& obj, const std::string& path, std::initializer_list<const char*> keys) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool ok = false;
      for (const char* k : keys) ok = ok || it.key() == k;
      if (!ok) fail(path.empty() ? it.key() : path + "." + it.key(), "unknown key");
    }
  }
  double number(const json& v, const std::string& path, double lo, double hi) const {
    if (!v.is_number()) fail(path, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi)
      fail(path, "expected a finite number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  template <std::size_t N>
  std::array<double, N> numbers(const json& v, const std::string& path, double lo, double hi) const {
    if (!v.is_array() || v.size() != N) fail(path, "expected an array of " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (std::size_t k = 0; k < N; ++k) out[k] = number(v[k], path + "[" + std::to_string(k) + "]", lo, hi);
    return out;
  }
};

// "scene": {"name": ..., "layout": 16 hex digits or ""}, the scene the map was built in.
MapOrigin read_origin(const Reader& r, const json& o) {
  if (!o.is_object()) r.fail("scene", "expected an object {\"name\": ..., \"layout\": ...}");
  r.only_keys(o, "scene", {"name", "layout"});
  const json& name = r.field(o, "scene", "name");
  if (!name.is_string()) r.fail("scene.name", "expected the scene's name, a string");
  const json& layout = r.field(o, "scene", "layout");
  const std::string l = layout.is_string() ? layout.get<std::string>() : "?";
  if (!l.empty() && (l.size() != 16 || l.find_first_not_of("0123456789abcdef") != std::string::npos))
    r.fail("scene.layout", "expected 16 lowercase hex digits (the scene's layout fingerprint), or \"\" for a map built outside a scene");
  return {name.get<std::string>(), l};
}

// "visited": [[i, j], ...], each cell on the grid and listed once.
void read_visited(const Reader& r, const json& v, VisitedGrid& out) {
  if (!v.is_array()) r.fail("visited", "expected an array of [i, j] cells");
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string p = "visited[" + std::to_string(k) + "]";
    const json& c = v[k];
    if (!c.is_array() || c.size() != 2 || !c[0].is_number_integer() || !c[1].is_number_integer())
      r.fail(p, "expected [i, j], two integers");
    const long long i = c[0].get<long long>(), jj = c[1].get<long long>();
    constexpr long long kHalf = VisitedGrid::kCells / 2;
    if (i < -kHalf || i >= kHalf || jj < -kHalf || jj >= kHalf)
      r.fail(p, "expected cell indices in [" + std::to_string(-kHalf) + ", " + std::to_string(kHalf - 1) + "]");
    const int ci = static_cast<int>(i), cj = static_cast<int>(jj);
    if (out.marked_cell(ci, cj)) r.fail(p, "cell listed twice");
    out.mark_cell(ci, cj);
  }
}

}  // namespace

TopoMap TopoMap::from_json_text(const std::string& text, const std::string& where) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw_json_error(text, where, e, "not a valid JSON map file");  // file:line:col, also for a number beyond a double (1e400)
  }
  Reader r{where};
  if (!j.is_object()) throw InputError(where, "expected a JSON object");
  const json& fmt = r.field(j, "", "format");
  if (!fmt.is_string() || fmt.get<std::string>() != kFormatName)
    r.fail("format", std::string("expected \"") + kFormatName + "\"");
  const json& ver = r.field(j, "", "version");
  if (!ver.is_number_integer() || ver.get<long long>() < 1 || ver.get<long long>() > kMapFormatVersion)
    r.fail("version", "unsupported map version (this build reads versions 1 to " + std::to_string(kMapFormatVersion) + ")");
  const long long version = ver.get<long long>();
  const bool has_visited = version >= 2;
  if (version >= 3) r.only_keys(j, "", {"format", "version", "scene", "nodes", "links", "visited"});
  else if (has_visited) r.only_keys(j, "", {"format", "version", "nodes", "links", "visited"});
  else r.only_keys(j, "", {"format", "version", "nodes", "links"});
  const json& nodes = r.field(j, "", "nodes");
  if (!nodes.is_array()) r.fail("nodes", "expected an array");
  const json& links = r.field(j, "", "links");
  if (!links.is_array()) r.fail("links", "expected an array");
  constexpr double kBig = 1e6;
  TopoMap m;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string p = "nodes[" + std::to_string(i) + "]";
    const json& o = nodes[i];
    if (!o.is_object()) r.fail(p, "expected an object");
    r.only_keys(o, p, {"gray", "sonar_m", "sonar_heading_rad", "x_m", "y_m", "assoc", "frontier"});
    Node n;
    n.gray = r.numbers<kCameraSectors>(r.field(o, p, "gray"), p + ".gray", 0.0, 255.0);
    n.sonar_m = r.numbers<kSonars>(r.field(o, p, "sonar_m"), p + ".sonar_m", 0.0, kBig);
    n.sonar_heading_rad = r.number(r.field(o, p, "sonar_heading_rad"), p + ".sonar_heading_rad", -kBig, kBig);
    n.x_m = r.number(r.field(o, p, "x_m"), p + ".x_m", -kBig, kBig);
    n.y_m = r.number(r.field(o, p, "y_m"), p + ".y_m", -kBig, kBig);
    n.assoc = r.numbers<kResourceTypes>(r.field(o, p, "assoc"), p + ".assoc", 0.0, 1.0);
    const json& fr = r.field(o, p, "frontier");
    if (!fr.is_boolean()) r.fail(p + ".frontier", "expected true or false");
    n.frontier = fr.get<bool>();
    n.created_s = -std::numeric_limits<double>::infinity();  // a loaded map is known
    m.nodes_.push_back(n);
    m.adj_.emplace_back();
  }
  const auto count = static_cast<double>(m.nodes_.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    const std::string p = "links[" + std::to_string(i) + "]";
    const json& o = links[i];
    if (!o.is_object()) r.fail(p, "expected an object");
    r.only_keys(o, p, {"a", "b", "dx_m", "dy_m"});
    const json& ja = r.field(o, p, "a");
    const json& jb = r.field(o, p, "b");
    if (!ja.is_number_integer()) r.fail(p + ".a", "expected a node index");
    if (!jb.is_number_integer()) r.fail(p + ".b", "expected a node index");
    const double a = r.number(ja, p + ".a", 0, count - 1), b = r.number(jb, p + ".b", 0, count - 1);
    if (a == b) r.fail(p + ".b", "a link must join two different nodes");
    const double dx = r.number(r.field(o, p, "dx_m"), p + ".dx_m", -kBig, kBig);
    const double dy = r.number(r.field(o, p, "dy_m"), p + ".dy_m", -kBig, kBig);
    if (m.linked(static_cast<int>(a), static_cast<int>(b))) r.fail(p, "duplicate link");
    m.add_link(static_cast<int>(a), static_cast<int>(b), dx, dy);
  }
  if (has_visited) read_visited(r, r.field(j, "", "visited"), m.visited_);
  if (version >= 3) m.origin_ = read_origin(r, r.field(j, "", "scene"));
  m.rebuild_grid();
  return m;
}

TopoMap TopoMap::load(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "cannot open map file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return from_json_text(ss.str(), path);
}

}  // namespace animat::nav
