#include "renderer.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace bodynav::sim {

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr float kFar = 1e6f;
// World coordinates are shifted by this before texture wrapping so that indices stay positive.
constexpr double kPositive = 4096.0;
constexpr double kLightCell_m = 0.25;
constexpr double kExposure = 0.72;

struct Hit {
  float d;              // horizontal distance, m
  float height;         // wall top, m
  int obstacle;         // polygon id or -1
  int tex;              // texture index
  const uint8_t* data;  // texels of the chosen mip level
  int lg;               // log2 side of that level
  int mask;
  int tx;       // texel column (constant along the wall's vertical line)
  float tpm_v;  // texels per metre vertically at that level
  int shade;    // 8.8 fixed point light × orientation
};

struct Column {
  int n = 0;
  Hit hit[Renderer::kMaxHits];
};

struct PixelRay {
  float col_off;    // azimuth in columns (body frame)
  float tan_el;     // tangent of elevation
  float inv_abs_t;  // 1 / |tan_el|, large when level
  uint8_t floor_lod;
  uint8_t ceil_lod;
  uint8_t top_lod_bias;
  uint8_t pad;
};

struct CameraTable {
  CameraModel model;
  double pixel_angle_rad = 0;
  std::vector<PixelRay> rays;
};

int lodFor(double footprint_texels, int levels) {
  if (footprint_texels <= 1.0) return 0;
  const int l = static_cast<int>(std::floor(std::log2(footprint_texels) + 0.5));
  return std::clamp(l, 0, levels - 1);
}

}  // namespace

struct Renderer::Impl {
  std::vector<CameraTable> cams;
  std::vector<Column> cols = std::vector<Column>(kColumns);
  std::vector<uint32_t> stamp = std::vector<uint32_t>(kColumns, 0);
  uint32_t cur = 0;
  std::vector<float> cs = std::vector<float>(kColumns), sn = std::vector<float>(kColumns);
  // Light map over the world's bounds (8.8 fixed point).
  std::vector<uint16_t> light;
  int light_w = 0, light_h = 0;
  double light_x0 = 0, light_y0 = 0;
  std::vector<int> wall_shade_dir;  // per wall orientation factor (8.8)
  // The walls each column's ray can meet from the last pose rendered (CSR: column c's walls are
  // col_walls[col_start[c] .. col_start[c + 1]), in index order), rebuilt when the pose moves.
  std::vector<uint32_t> col_start = std::vector<uint32_t>(kColumns + 1, 0);
  std::vector<uint32_t> col_walls;
  std::vector<int32_t> span_from, span_len;  // per wall: first column and count (scratch)
  double walls_x = NAN, walls_y = NAN;
  bool cull = true;  // false: every wall in every column (the reference the tests compare with)
  void bucketWalls(const World& world, double ox, double oy);
};

// bucketWalls wraps column indices with a mask.
static_assert((Renderer::kColumns & (Renderer::kColumns - 1)) == 0, "kColumns: a power of two");

void Renderer::Impl::bucketWalls(const World& world, double ox, double oy) {
  // A segment seen from a point off its line subtends the shorter arc between its ends' bearings,
  // and only the rays within that arc can meet it. Each wall goes to the columns of its arc and
  // two more on each side (the rays' directions are floats; one column is 0.044°); a wall whose
  // arc is near 180° (the point on or next to its line) goes to every column. castColumn's exact
  // test is unchanged and sees the walls in the same order, so the image is the same, bit for
  // bit, as testing every wall in every column (Renderer.WallCullingLeavesTheImageAsItWas).
  // bench_render, 4 x 640x480 per frame, median of 5 runs interleaved with the build before:
  // mezzanine (334 walls) 16.4 -> 11.1 ms, office-loop (239) 15.3 -> 11.6, home (94) 12.9 -> 12.3.
  walls_x = ox, walls_y = oy;
  const size_t n = world.walls.size();
  span_from.resize(n), span_len.resize(n);
  std::fill(col_start.begin(), col_start.end(), 0);
  constexpr double kPerRad = kColumns / kTwoPi;
  constexpr int kMargin = 2;
  for (size_t i = 0; i < n; ++i) {
    const Wall& w = world.walls[i];
    const double ax = w.a.x - ox, ay = w.a.y - oy, bx = w.b.x - ox, by = w.b.y - oy;
    const double ta = std::atan2(ay, ax), tb = std::atan2(by, bx);
    double d = tb - ta;
    d -= kTwoPi * std::floor((d + M_PI) / kTwoPi);  // (-pi, pi]
    int from = 0, len = kColumns;
    if (cull && std::hypot(ax, ay) > 1e-6 && std::hypot(bx, by) > 1e-6 &&
        std::fabs(d) < M_PI - 0.01) {
      const double lo = d >= 0 ? ta : tb;
      // Column c's ray is at (c + 0.5) / kPerRad.
      from = static_cast<int>(std::floor(lo * kPerRad - 0.5)) - kMargin;
      len =
          std::min(kColumns, static_cast<int>(std::ceil(std::fabs(d) * kPerRad)) + 2 + 2 * kMargin);
      from = ((from % kColumns) + kColumns) % kColumns;
    }
    span_from[i] = from, span_len[i] = len;
    for (int k = 0; k < len; ++k) ++col_start[static_cast<size_t>((from + k) & (kColumns - 1)) + 1];
  }
  for (int c = 0; c < kColumns; ++c)
    col_start[static_cast<size_t>(c) + 1] += col_start[static_cast<size_t>(c)];
  col_walls.resize(col_start[kColumns]);
  thread_local std::vector<uint32_t> fill;
  fill.assign(col_start.begin(), col_start.end() - 1);
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < span_len[i]; ++k)
      col_walls[fill[static_cast<size_t>((span_from[i] + k) & (kColumns - 1))]++] =
          static_cast<uint32_t>(i);
}

Renderer::Renderer(const World& world, std::vector<Texture> textures)
    : world_(world), textures_(std::move(textures)), impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  for (int c = 0; c < kColumns; ++c) {
    const double a = (c + 0.5) * kTwoPi / kColumns;
    m.cs[static_cast<size_t>(c)] = static_cast<float>(std::cos(a));
    m.sn[static_cast<size_t>(c)] = static_cast<float>(std::sin(a));
  }
  // Light map with a margin around the walls.
  m.light_x0 = world.min.x - 2;
  m.light_y0 = world.min.y - 2;
  m.light_w = static_cast<int>((world.max.x - world.min.x + 4) / kLightCell_m) + 1;
  m.light_h = static_cast<int>((world.max.y - world.min.y + 4) / kLightCell_m) + 1;
  m.light.resize(static_cast<size_t>(m.light_w) * m.light_h);
  for (int j = 0; j < m.light_h; ++j)
    for (int i = 0; i < m.light_w; ++i) {
      const double x = m.light_x0 + (i + 0.5) * kLightCell_m,
                   y = m.light_y0 + (j + 0.5) * kLightCell_m;
      double L = world.ambient;
      for (const auto& l : world.lights) {
        const double d = std::hypot(x - l.at.x, y - l.at.y) / l.radius_m;
        L += l.intensity / (1.0 + d * d);
      }
      // kExposure maps a typical lit room (light ~1) to mid-high grey, as an auto-exposed camera.
      m.light[static_cast<size_t>(j) * m.light_w + i] =
          static_cast<uint16_t>(std::clamp(L * kExposure * 256.0, 8.0, 1023.0));
    }
  // Walls facing different ways are lit differently (a soft skylight from one side).
  for (const auto& w : world.walls) {
    const double ex = w.b.x - w.a.x, ey = w.b.y - w.a.y, len = std::hypot(ex, ey);
    const double nx = -ey / len, ny = ex / len;
    const double f = 0.78 + 0.22 * std::fabs(nx * 0.6 + ny * 0.8);
    m.wall_shade_dir.push_back(static_cast<int>(f * 256));
  }
}

Renderer::~Renderer() = default;

int Renderer::addCamera(const CameraModel& cam) {
  CameraTable t;
  t.model = cam;
  const double f = (cam.width / 2.0) / std::tan(cam.hfov_deg * M_PI / 360.0);
  t.pixel_angle_rad = 1.0 / f;
  const double cy = std::cos(cam.yaw_deg * M_PI / 180), sy = std::sin(cam.yaw_deg * M_PI / 180);
  const double cp = std::cos(cam.pitch_deg * M_PI / 180), sp = std::sin(cam.pitch_deg * M_PI / 180);
  const double cr = std::cos(cam.roll_deg * M_PI / 180), sr = std::sin(cam.roll_deg * M_PI / 180);
  const Texture& floor_tex = textures_[static_cast<size_t>(world_.floor_texture)];
  const Texture& ceil_tex = textures_[static_cast<size_t>(world_.ceiling_texture)];
  const double H = world_.ceiling_height_m, hc = cam.height_m;
  t.rays.resize(static_cast<size_t>(cam.width) * cam.height);
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      // Camera frame: right, down, forward → body-aligned frame before mounting: fwd, left, up.
      const double xr = (u + 0.5 - cam.width / 2.0) / f, yd = (v + 0.5 - cam.height / 2.0) / f;
      double fwd = 1, left = -xr, up = -yd;
      // Roll about forward (clockwise seen from behind: image content turns counter-clockwise).
      double l2 = left * cr - up * sr, u2 = left * sr + up * cr;
      left = l2, up = u2;
      // Pitch about left (positive: forward tilts up).
      double f2 = fwd * cp - up * sp, u3 = fwd * sp + up * cp;
      fwd = f2, up = u3;
      // Yaw about up (positive: to the left).
      double f3 = fwd * cy - left * sy, l3 = fwd * sy + left * cy;
      fwd = f3, left = l3;
      const double horiz = std::hypot(fwd, left);
      const double az = std::atan2(left, fwd);
      const double tan_el = up / horiz;
      PixelRay& r = t.rays[static_cast<size_t>(v) * cam.width + u];
      r.col_off = static_cast<float>(az * kColumns / kTwoPi);
      r.tan_el = static_cast<float>(tan_el);
      r.inv_abs_t = std::fabs(tan_el) > 1e-6 ? static_cast<float>(1.0 / std::fabs(tan_el)) : kFar;
      // Footprint of one pixel on the floor/ceiling plane (the larger, along-view extent).
      const double at = std::max(std::fabs(tan_el), 1e-4);
      const double ang = t.pixel_angle_rad * horiz;  // pixel angle shrinks towards the image edges
      const double sec = std::sqrt(1 + at * at);
      const double dist_floor = hc / at, dist_ceil = (H - hc) / at;
      const double fp_floor = ang * dist_floor * sec / at * sec;
      const double fp_ceil = ang * dist_ceil * sec / at * sec;
      r.floor_lod = static_cast<uint8_t>(
          lodFor(fp_floor * floor_tex.texels_per_m_u, static_cast<int>(floor_tex.mips.size())));
      r.ceil_lod = static_cast<uint8_t>(
          lodFor(fp_ceil * ceil_tex.texels_per_m_u, static_cast<int>(ceil_tex.mips.size())));
      r.top_lod_bias = 0;
      r.pad = 0;
    }
  impl_->cams.push_back(std::move(t));
  return static_cast<int>(impl_->cams.size()) - 1;
}

void Renderer::setWallCulling(bool on) {
  impl_->cull = on;
  impl_->walls_x = impl_->walls_y = NAN;
}

const CameraModel& Renderer::camera(int id) const {
  return impl_->cams[static_cast<size_t>(id)].model;
}

WallHit Renderer::castRay(double ox, double oy, double angle) const {
  WallHit best{1e18, -1};
  const double dx = std::cos(angle), dy = std::sin(angle);
  for (size_t i = 0; i < world_.walls.size(); ++i) {
    const Wall& w = world_.walls[i];
    const double ex = w.b.x - w.a.x, ey = w.b.y - w.a.y;
    const double den = dx * ey - dy * ex;
    if (std::fabs(den) < 1e-12) continue;
    const double fx = w.a.x - ox, fy = w.a.y - oy;
    const double t = (fx * ey - fy * ex) / den;
    const double s = (fx * dy - fy * dx) / den;
    if (t > 1e-6 && s >= 0 && s <= 1 && t < best.distance_m) best = {t, static_cast<int>(i)};
  }
  return best;
}

void Renderer::render(int id, const BodyPose& pose, uint8_t* out, int stride, float gain) {
  auto& m = *impl_;
  const CameraTable& cam = m.cams[static_cast<size_t>(id)];
  const int W = cam.model.width, Hh = cam.model.height;
  const float hc = static_cast<float>(cam.model.height_m + pose.bob_m);
  const float Hc = static_cast<float>(world_.ceiling_height_m);
  const float above = Hc - hc;
  const double ox = pose.x_m, oy = pose.y_m;
  const double yaw_cols = pose.yaw_rad * kColumns / kTwoPi;
  const double base = yaw_cols - std::floor(yaw_cols / kColumns) * kColumns + kColumns * 64.0;
  const float basef = static_cast<float>(base);
  if (++m.cur == 0) {  // stamp wrapped: invalidate everything
    std::fill(m.stamp.begin(), m.stamp.end(), 0);
    m.cur = 1;
  }
  const int gain256 = static_cast<int>(std::clamp(gain, 0.0f, 8.0f) * 256.0f);
  if (ox != m.walls_x || oy != m.walls_y) m.bucketWalls(world_, ox, oy);

  const Texture& ftex = textures_[static_cast<size_t>(world_.floor_texture)];
  const Texture& ctex = textures_[static_cast<size_t>(world_.ceiling_texture)];
  const double pixel_angle = cam.pixel_angle_rad;

  auto lightAt = [&](double x, double y) -> int {
    int i = static_cast<int>((x - m.light_x0) * (1.0 / kLightCell_m));
    int j = static_cast<int>((y - m.light_y0) * (1.0 / kLightCell_m));
    i = std::clamp(i, 0, m.light_w - 1);
    j = std::clamp(j, 0, m.light_h - 1);
    return m.light[static_cast<size_t>(j) * m.light_w + i];
  };

  auto castColumn = [&](int c) {
    Column& col = m.cols[static_cast<size_t>(c)];
    col.n = 0;
    const double dx = m.cs[static_cast<size_t>(c)], dy = m.sn[static_cast<size_t>(c)];
    double su[kMaxHits];
    int wi[kMaxHits];
    const uint32_t* wl = m.col_walls.data() + m.col_start[static_cast<size_t>(c)];
    const uint32_t* wl_end = m.col_walls.data() + m.col_start[static_cast<size_t>(c) + 1];
    for (; wl != wl_end; ++wl) {
      const size_t i = *wl;
      const Wall& w = world_.walls[i];
      const double ex = w.b.x - w.a.x, ey = w.b.y - w.a.y;
      const double den = dx * ey - dy * ex;
      if (std::fabs(den) < 1e-12) continue;
      const double fx = w.a.x - ox, fy = w.a.y - oy;
      const double t = (fx * ey - fy * ex) / den;
      if (t <= 1e-4) continue;
      const double s = (fx * dy - fy * dx) / den;
      if (s < 0 || s > 1) continue;
      if (col.n == kMaxHits && t >= col.hit[kMaxHits - 1].d) continue;
      // Insertion into the distance-sorted list.
      int k = std::min(col.n, kMaxHits - 1);
      while (k > 0 && col.hit[k - 1].d > t) {
        col.hit[k] = col.hit[k - 1];
        su[k] = su[k - 1];
        wi[k] = wi[k - 1];
        --k;
      }
      col.hit[k].d = static_cast<float>(t);
      su[k] = s;
      wi[k] = static_cast<int>(i);
      if (col.n < kMaxHits) ++col.n;
    }
    // Nothing behind the first full-height wall is visible.
    for (int k = 0; k < col.n; ++k)
      if (world_.walls[static_cast<size_t>(wi[k])].height_m >= world_.ceiling_height_m - 1e-3) {
        col.n = k + 1;
        break;
      }
    for (int k = 0; k < col.n; ++k) {
      const Wall& w = world_.walls[static_cast<size_t>(wi[k])];
      Hit& h = col.hit[k];
      const Texture& tex = textures_[static_cast<size_t>(w.texture)];
      const double len = std::hypot(w.b.x - w.a.x, w.b.y - w.a.y);
      const double u_m = su[k] * len + w.u_offset_m;
      const double fp = h.d * pixel_angle * std::max(tex.texels_per_m_u, tex.texels_per_m_v);
      const int L = lodFor(fp, static_cast<int>(tex.mips.size()));
      const MipLevel& lvl = tex.mips[static_cast<size_t>(L)];
      const double scale = 1.0 / static_cast<double>(1 << L);
      h.height = static_cast<float>(w.height_m);
      h.obstacle = w.obstacle;
      h.tex = w.texture;
      h.data = lvl.texels.data();
      h.lg = lvl.log2_size;
      h.mask = (1 << lvl.log2_size) - 1;
      h.tx = static_cast<int>(std::floor((u_m + kPositive) * tex.texels_per_m_u * scale)) & h.mask;
      h.tpm_v = static_cast<float>(tex.texels_per_m_v * scale);
      const double hx = ox + dx * (h.d - 0.05), hy = oy + dy * (h.d - 0.05);
      h.shade = (lightAt(hx, hy) * m.wall_shade_dir[static_cast<size_t>(wi[k])]) >> 8;
    }
  };

  auto samplePlane = [&](const Texture& tex, int lod, double px, double py,
                         int shade_extra) -> int {
    const MipLevel& lvl = tex.mips[static_cast<size_t>(lod)];
    const double scale = 1.0 / static_cast<double>(1 << lod);
    const int mask = (1 << lvl.log2_size) - 1;
    const int tx = static_cast<int>((px + kPositive) * tex.texels_per_m_u * scale) & mask;
    const int ty = static_cast<int>((py + kPositive) * tex.texels_per_m_v * scale) & mask;
    const int texel = lvl.texels[(static_cast<size_t>(ty) << lvl.log2_size) + tx];
    return (texel * ((lightAt(px, py) * shade_extra) >> 8));
  };

  for (int v = 0; v < Hh; ++v) {
    uint8_t* row = out + static_cast<size_t>(v) * stride;
    const PixelRay* rays = cam.rays.data() + static_cast<size_t>(v) * W;
    for (int u = 0; u < W; ++u) {
      const PixelRay& r = rays[u];
      const int c = static_cast<int>(basef + r.col_off) & (kColumns - 1);
      if (m.stamp[static_cast<size_t>(c)] != m.cur) {
        castColumn(c);
        m.stamp[static_cast<size_t>(c)] = m.cur;
      }
      const Column& col = m.cols[static_cast<size_t>(c)];
      const float t = r.tan_el;
      const float rplane = (t < 0 ? hc : above) * r.inv_abs_t;
      int val = -1;
      for (int k = 0; k < col.n; ++k) {
        const Hit& h = col.hit[k];
        if (h.d >= rplane) break;
        const float z = hc + h.d * t;
        if (z <= h.height) {
          const int ty = static_cast<int>((1024.0f - z) * h.tpm_v) & h.mask;
          val = h.data[(ty << h.lg) + h.tx] * h.shade;
          break;
        }
        if (t < 0 && h.obstacle >= 0 && k + 1 < col.n && col.hit[k + 1].obstacle == h.obstacle &&
            hc + col.hit[k + 1].d * t <= h.height) {
          // The ray comes down onto the obstacle's top between its front and back faces.
          const double dtop = (hc - h.height) * r.inv_abs_t;
          const double px = ox + dtop * m.cs[static_cast<size_t>(c)];
          const double py = oy + dtop * m.sn[static_cast<size_t>(c)];
          const Texture& tt = textures_[static_cast<size_t>(h.tex)];
          const int lod = std::clamp(static_cast<int>(r.floor_lod) - 1, 0,
                                     static_cast<int>(tt.mips.size()) - 1);
          val = samplePlane(tt, lod, px, py, 230);
          break;
        }
      }
      if (val < 0) {
        if (rplane > 500.0f) {
          val = 128 * 256;
        } else {
          const double px = ox + rplane * m.cs[static_cast<size_t>(c)];
          const double py = oy + rplane * m.sn[static_cast<size_t>(c)];
          val = t < 0 ? samplePlane(ftex, r.floor_lod, px, py, 256)
                      : samplePlane(ctex, r.ceil_lod, px, py, 256);
        }
      }
      const int o = (val >> 8) * gain256 >> 8;
      row[u] = static_cast<uint8_t>(o > 255 ? 255 : o);
    }
  }
}

}  // namespace bodynav::sim
