// Triangle rasterisation with edge functions evaluated at pixel centres and 1/z interpolated
// depth; every loop runs in a fixed order, so the same scene always gives the same bytes.
#include "viz/raster.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mpyr::viz {
namespace {

constexpr int kLongitudes = 16, kLatitudes = 10;  // tessellation of spheres and capsule caps
constexpr double kNear = 0.05;                    // m; triangles reaching closer are skipped

const V3 kLight = normalized(V3{0.35, -0.45, 1.0});

// Rings of a sphere (or capsule: the two hemispheres pushed apart by +-half_length) as
// quads between consecutive rings.
void add_round(std::vector<V3>& out, const Shape& s, double radius, double half_length) {
  std::vector<std::vector<V3>> rings;
  auto add_ring = [&](double lat, double z_offset) {
    std::vector<V3> ring;
    for (int j = 0; j < kLongitudes; ++j) {
      const double lon = 2 * std::numbers::pi * j / kLongitudes;
      ring.push_back(s.pose.apply({radius * std::cos(lat) * std::cos(lon), radius * std::cos(lat) * std::sin(lon),
                                   radius * std::sin(lat) + z_offset}));
    }
    rings.push_back(ring);
  };
  for (int i = 0; i <= kLatitudes / 2; ++i) add_ring(-std::numbers::pi / 2 + std::numbers::pi * i / kLatitudes, -half_length);
  for (int i = kLatitudes / 2; i <= kLatitudes; ++i) add_ring(-std::numbers::pi / 2 + std::numbers::pi * i / kLatitudes, half_length);
  for (size_t r = 0; r + 1 < rings.size(); ++r) {
    for (int j = 0; j < kLongitudes; ++j) {
      const int k = (j + 1) % kLongitudes;
      const V3 a = rings[r][j], b = rings[r][k], c = rings[r + 1][k], d = rings[r + 1][j];
      out.insert(out.end(), {a, b, c, a, c, d});
    }
  }
}

void add_box(std::vector<V3>& out, const Shape& s) {
  V3 corner[8];
  for (int i = 0; i < 8; ++i) {
    corner[i] = s.pose.apply({(i & 1 ? 1 : -1) * s.size.x, (i & 2 ? 1 : -1) * s.size.y, (i & 4 ? 1 : -1) * s.size.z});
  }
  constexpr int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    out.insert(out.end(), {corner[f[0]], corner[f[1]], corner[f[2]], corner[f[0]], corner[f[2]], corner[f[3]]});
  }
}

std::uint8_t to_byte(double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

void raster_triangle(Image& image, const Camera& camera, V3 a, V3 b, V3 c, Rgb color, bool ghost) {
  V3 normal = normalized(cross(b - a, c - a));
  if (dot(normal, camera.eye - a) < 0) normal = -1.0 * normal;
  const double shade = 0.35 + 0.65 * std::max(0.0, dot(normal, kLight));
  const Rgb lit{to_byte(color[0] * shade), to_byte(color[1] * shade), to_byte(color[2] * shade)};

  const V3 ca = camera.to_camera(a), cb = camera.to_camera(b), cc = camera.to_camera(c);
  if (ca.z < kNear || cb.z < kNear || cc.z < kNear) return;
  const Projected p[3] = {camera.project_camera(ca), camera.project_camera(cb), camera.project_camera(cc)};
  const double area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x);
  if (std::abs(area) < 1e-12) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({p[0].x, p[1].x, p[2].x}))));
  const int x1 = std::min(image.width - 1, static_cast<int>(std::ceil(std::max({p[0].x, p[1].x, p[2].x}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({p[0].y, p[1].y, p[2].y}))));
  const int y1 = std::min(image.height - 1, static_cast<int>(std::ceil(std::max({p[0].y, p[1].y, p[2].y}))));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      // Barycentric weights from edge functions; a pixel on an edge belongs to the triangle.
      const double w0 = ((p[1].x - px) * (p[2].y - py) - (p[1].y - py) * (p[2].x - px)) / area;
      const double w1 = ((p[2].x - px) * (p[0].y - py) - (p[2].y - py) * (p[0].x - px)) / area;
      const double w2 = 1.0 - w0 - w1;
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      const double depth = 1.0 / (w0 / p[0].depth + w1 / p[1].depth + w2 / p[2].depth);
      const size_t i = static_cast<size_t>(y) * image.width + x;
      if (depth >= image.depth[i]) continue;
      if (ghost) {
        const Rgb under = image.at(x, y);
        image.set(x, y, {to_byte(0.55 * under[0] + 0.45 * lit[0]), to_byte(0.55 * under[1] + 0.45 * lit[1]),
                         to_byte(0.55 * under[2] + 0.45 * lit[2])});
      } else {
        image.depth[i] = static_cast<float>(depth);
        image.set(x, y, lit);
      }
    }
  }
}

}  // namespace

std::vector<V3> tessellate(const Shape& s) {
  std::vector<V3> out;
  switch (s.type) {
    case engine::GeomType::Sphere: add_round(out, s, s.size.x, 0.0); break;
    case engine::GeomType::Capsule: add_round(out, s, s.size.x, s.size.y); break;
    case engine::GeomType::Box: add_box(out, s); break;
    case engine::GeomType::Plane: break;  // the floor is drawn by draw_floor
  }
  return out;
}

void draw_shape(Image& image, const Camera& camera, const Shape& shape) {
  const std::vector<V3> triangles = tessellate(shape);
  for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
    raster_triangle(image, camera, triangles[t], triangles[t + 1], triangles[t + 2], shape.color, shape.ghost);
  }
}

void draw_floor(Image& image, const Camera& camera, const FloorStyle& style) {
  const V3 forward = camera.forward();
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const V3 ray = camera.ray(x + 0.5, y + 0.5);
      Rgb color = style.sky;
      if (ray.z < 0) {
        const double t = -camera.eye.z / ray.z;
        const V3 hit = camera.eye + t * ray;
        if (t > 0 && norm(hit - camera.eye) < style.far) {
          const auto near_line = [&](double v) {
            const double m = v / style.line_spacing - std::floor(v / style.line_spacing + 0.5);
            return std::abs(m) * style.line_spacing < 0.5 * style.line_width;
          };
          // Lines thinner than a pixel alias into noise far away, so they stop at line_far.
          const bool line = t < style.line_far && (near_line(hit.x) || near_line(hit.y));
          color = line ? style.line : style.floor;
          image.depth[static_cast<size_t>(y) * image.width + x] = static_cast<float>(t * dot(ray, forward));
        }
      }
      image.set(x, y, color);
    }
  }
}

Image downsample(const Image& image, int factor) {
  if (factor <= 1) return image;
  Image out(image.width / factor, image.height / factor, {0, 0, 0});
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        for (int dx = 0; dx < factor; ++dx) {
          const Rgb c = image.at(x * factor + dx, y * factor + dy);
          for (int k = 0; k < 3; ++k) sum[k] += c[k];
        }
      }
      const int n = factor * factor;
      out.set(x, y, {static_cast<std::uint8_t>((sum[0] + n / 2) / n), static_cast<std::uint8_t>((sum[1] + n / 2) / n),
                     static_cast<std::uint8_t>((sum[2] + n / 2) / n)});
    }
  }
  return out;
}

}  // namespace mpyr::viz
