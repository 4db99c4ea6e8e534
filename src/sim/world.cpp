#include "world.h"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>

#include "bodynav/common/config_reader.h"

namespace fs = std::filesystem;

namespace bodynav::sim {

double Route::length() const {
  double len = 0;
  for (size_t i = 1; i < points.size(); ++i)
    len += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
  return len;
}

const Route* World::route(const std::string& name) const {
  for (const auto& r : routes)
    if (r.name == name) return &r;
  return nullptr;
}

std::string World::routeNames() const {
  std::string s;
  for (const auto& r : routes) s += (s.empty() ? "" : ", ") + r.name;
  return s;
}

namespace {

constexpr double kMaxCoord = 5000.0;

Vec2 readPoint(config::Reader& r, const std::string& key) {
  auto v = r.numbers(key, 2, -kMaxCoord, kMaxCoord);
  return {v[0], v[1]};
}

Vec2 asPoint(config::Reader& e) {
  if (!e.isSequence() || e.size() != 2) e.fail("", "expected a point [x, y]");
  return {e.element(0).asNumber(-kMaxCoord, kMaxCoord),
          e.element(1).asNumber(-kMaxCoord, kMaxCoord)};
}

std::vector<Vec2> readPoints(config::Reader& r, const std::string& key, size_t min_count) {
  std::vector<Vec2> pts;
  for (auto& e : r.sequence(key)) pts.push_back(asPoint(e));
  if (pts.size() < min_count)
    r.fail(key, "needs at least " + std::to_string(min_count) + " points, found " +
                    std::to_string(pts.size()));
  return pts;
}

// texture: NAME or [NAME, NAME, ...] (cycled per segment)
std::vector<int> readTextureRefs(config::Reader& r, const std::map<std::string, int>& names,
                                 std::string& known) {
  std::vector<std::string> refs;
  if (!r.has("texture")) r.fail("texture", "missing (a texture name or a list of names)");
  if (r.hasList("texture")) {
    auto list = r.child("texture");
    for (size_t i = 0; i < list.size(); ++i) refs.push_back(list.element(i).asString());
  } else {
    refs.push_back(r.string("texture"));
  }
  std::vector<int> out;
  for (const auto& n : refs) {
    auto it = names.find(n);
    if (it == names.end())
      r.fail("texture", "unknown texture '" + n + "' (defined: " + known + ")");
    out.push_back(it->second);
  }
  if (out.empty()) r.fail("texture", "the list is empty");
  return out;
}

TextureSpec readTexture(config::Reader& t, const std::string& name) {
  TextureSpec s;
  s.name = name;
  s.photo = t.string("photo", "");
  if (t.has("crop")) {
    auto c = t.numbers("crop", 4, 0.0, 1.0);
    for (int i = 0; i < 4; ++i) s.crop[i] = c[static_cast<size_t>(i)];
    if (s.crop[2] <= 0.01 || s.crop[3] <= 0.01 || s.crop[0] + s.crop[2] > 1.0001 ||
        s.crop[1] + s.crop[3] > 1.0001)
      t.fail("crop", "[x, y, w, h] must lie inside [0, 1] with w, h > 0.01");
  }
  s.width_m = t.number("width_m", 0.05, 100, 2.0);
  s.height_m = t.number("height_m", 0.05, 100, s.width_m);
  s.contrast = t.number("contrast", 0.0, 4.0, 1.0);
  s.brightness = t.number("brightness", 0.1, 3.0, 1.0);
  s.plain = static_cast<int>(t.integer("plain", 0, 255, -1));
  s.noise = t.number("noise", 0.0, 60.0, 0.0);
  s.procedural = t.choice("procedural", {"blobs", "bricks", "tiles", "grain", "stripes"}, "blobs");
  if (s.photo.empty() && s.plain < 0 && !t.has("procedural"))
    t.fail("", "texture '" + name + "' needs photo, plain or procedural");
  return s;
}

}  // namespace

Result<World> loadWorld(const std::string& path) {
  World w;
  w.file = path;
  try {
    auto r = config::Reader::fromFile(path);
    w.name = r.string("name");
    w.description = r.string("description", "");

    std::map<std::string, int> tex_index;
    std::string known;
    auto textures = r.child("textures");
    if (!textures.isMap()) textures.fail("", "expected a map of name: {texture}");
    for (const auto& name : textures.keys()) {
      auto t = textures.child(name);
      tex_index[name] = static_cast<int>(w.textures.size());
      w.textures.push_back(readTexture(t, name));
      known += (known.empty() ? "" : ", ") + name;
    }
    if (w.textures.empty()) textures.fail("", "at least one texture is needed");

    auto ceiling = r.child("ceiling");
    w.ceiling_height_m = ceiling.number("height_m", 1.8, 30.0);
    w.ceiling_texture = readTextureRefs(ceiling, tex_index, known)[0];
    auto floor = r.child("floor");
    w.floor_texture = readTextureRefs(floor, tex_index, known)[0];

    if (auto lighting = r.optionalChild("lighting")) {
      w.ambient = lighting->number("ambient", 0.05, 2.0, 0.6);
      if (lighting->has("lights"))
        for (auto& l : lighting->sequence("lights")) {
          Light li;
          li.at = readPoint(l, "at");
          li.intensity = l.number("intensity", 0.0, 3.0, 0.5);
          li.radius_m = l.number("radius_m", 0.1, 100.0, 5.0);
          w.lights.push_back(li);
        }
    }

    int seg_counter = 0;
    for (auto& wr : r.sequence("walls")) {
      const double h = wr.number("height_m", 0.05, 30.0, w.ceiling_height_m);
      auto refs = readTextureRefs(wr, tex_index, known);
      std::vector<Vec2> pts;
      bool closed = false;
      int kinds = 0;
      if (wr.has("from")) {
        pts = {readPoint(wr, "from"), readPoint(wr, "to")};
        ++kinds;
      }
      if (wr.has("polyline")) {
        pts = readPoints(wr, "polyline", 2);
        closed = wr.boolean("closed", false);
        ++kinds;
      }
      if (wr.has("polygon")) {
        pts = readPoints(wr, "polygon", 3);
        closed = true;
        ++kinds;
      }
      if (wr.has("box")) {
        auto b = wr.numbers("box", 4, -kMaxCoord, kMaxCoord);
        if (b[2] <= b[0] || b[3] <= b[1])
          wr.fail("box", "expected [x0, y0, x1, y1] with x1 > x0, y1 > y0");
        pts = {{b[0], b[1]}, {b[2], b[1]}, {b[2], b[3]}, {b[0], b[3]}};
        closed = true;
        ++kinds;
      }
      if (kinds != 1) wr.fail("", "a wall needs exactly one of from/to, polyline, polygon or box");
      const int obstacle =
          (closed && h < w.ceiling_height_m - 1e-6) || wr.has("polygon") || wr.has("box")
              ? w.obstacle_count++
              : -1;
      const size_t nseg = closed ? pts.size() : pts.size() - 1;
      double u = wr.number("u_offset_m", -1000, 1000, 0.37 * seg_counter);
      for (size_t i = 0; i < nseg; ++i) {
        Wall seg;
        seg.a = pts[i];
        seg.b = pts[(i + 1) % pts.size()];
        if (std::hypot(seg.b.x - seg.a.x, seg.b.y - seg.a.y) < 1e-6)
          wr.fail("", "has a zero-length segment at point " + std::to_string(i));
        seg.height_m = h;
        seg.texture = refs[i % refs.size()];
        seg.u_offset_m = u;
        seg.obstacle = obstacle;
        u += std::hypot(seg.b.x - seg.a.x, seg.b.y - seg.a.y);
        w.walls.push_back(seg);
        ++seg_counter;
      }
    }
    if (w.walls.empty()) r.fail("walls", "at least one wall is needed");

    for (auto& rr : r.sequence("routes")) {
      Route route;
      route.name = rr.string("name");
      const std::string kind = rr.choice("kind", {"path", "spin"}, "path");
      if (kind == "spin") {
        route.kind = Route::Kind::Spin;
        route.at = readPoint(rr, "at");
        route.turns = rr.number("turns", 0.25, 20.0, 2.0);
        route.start_yaw_deg = rr.number("start_yaw_deg", -360, 360, 0);
      } else {
        route.points = readPoints(rr, "points", 2);
      }
      if (w.route(route.name)) rr.fail("name", "route '" + route.name + "' is defined twice");
      w.routes.push_back(route);
    }
    if (w.routes.empty()) r.fail("routes", "at least one route is needed");
    if (r.has("places"))
      for (auto& pr : r.sequence("places")) {
        Place p;
        p.name = pr.string("name");
        p.at = readPoint(pr, "at");
        w.places.push_back(p);
      }
    r.finish();
  } catch (const config::ConfigError& e) {
    return makeError(e.what());
  }
  w.min = {1e18, 1e18};
  w.max = {-1e18, -1e18};
  for (const auto& s : w.walls)
    for (const Vec2& p : {s.a, s.b}) {
      w.min.x = std::min(w.min.x, p.x);
      w.min.y = std::min(w.min.y, p.y);
      w.max.x = std::max(w.max.x, p.x);
      w.max.y = std::max(w.max.y, p.y);
    }
  return w;
}

std::vector<std::string> worldSearchPath() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("BODYNAV_WORLDS")) {
    std::string s = env;
    size_t pos = 0;
    while (pos <= s.size()) {
      const size_t end = s.find(':', pos);
      const std::string part =
          s.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      if (!part.empty()) out.push_back(part);
      if (end == std::string::npos) break;
      pos = end + 1;
    }
  }
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back((exe.parent_path().parent_path() / "share/bodynav/worlds").string());
#ifdef BODYNAV_SOURCE_DIR
  out.push_back(std::string(BODYNAV_SOURCE_DIR) + "/src/sim/worlds");
#endif
  return out;
}

Result<std::string> findWorld(const std::string& name) {
  if (name.empty()) return makeError("world: empty name");
  if (name.size() > 5 && name.substr(name.size() - 5) == ".yaml") {
    if (!fs::exists(name)) return makeError(name + ": world file not found");
    return name;
  }
  if (name.find('/') != std::string::npos || name[0] == '.')
    return makeError("world '" + name + "': not a world name (use a name or a .yaml path)");
  std::string names;
  for (const auto& dir : worldSearchPath()) {
    const fs::path p = fs::path(dir) / (name + ".yaml");
    if (fs::exists(p)) return p.string();
  }
  for (const auto& dir : worldSearchPath()) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".yaml")
        names += (names.empty() ? "" : ", ") + e.path().stem().string();
    if (!names.empty()) break;
  }
  return makeError("unknown world '" + name +
                   "' (known: " + (names.empty() ? "none found" : names) + ")");
}

bool segmentHitsWall(const World& w, Vec2 a, Vec2 b, double min_height_m) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  for (const auto& s : w.walls) {
    if (s.height_m < min_height_m) continue;
    const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
    const double den = dx * ey - dy * ex;
    if (std::fabs(den) < 1e-12) continue;
    const double fx = s.a.x - a.x, fy = s.a.y - a.y;
    const double t = (fx * ey - fy * ex) / den;
    const double u = (fx * dy - fy * dx) / den;
    if (t >= 0 && t <= 1 && u >= 0 && u <= 1) return true;
  }
  return false;
}

double wallClearance(const World& w, Vec2 p, double min_height_m) {
  Vec2 q;
  return nearestWallPoint(w, p, min_height_m, q);
}

double nearestWallPoint(const World& w, Vec2 p, double min_height_m, Vec2& nearest) {
  double best = std::numeric_limits<double>::infinity();
  nearest = p;
  for (const auto& s : w.walls) {
    if (s.height_m < min_height_m) continue;
    const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
    const double len2 = ex * ex + ey * ey;
    double t = len2 > 0 ? ((p.x - s.a.x) * ex + (p.y - s.a.y) * ey) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Vec2 q{s.a.x + t * ex, s.a.y + t * ey};
    const double d = std::hypot(q.x - p.x, q.y - p.y);
    if (d < best) best = d, nearest = q;
  }
  return best;
}

}  // namespace bodynav::sim
