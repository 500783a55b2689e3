// Frame selection, cameras, scene assembly and grid layout of filmstrips.
#include "viz/filmstrip.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "viz/font.hpp"

namespace mpyr::viz {
namespace {

Rgb rgb_of(const std::array<float, 4>& rgba) {
  auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return {byte(rgba[0]), byte(rgba[1]), byte(rgba[2])};
}

const Rgb kGhostColor{90, 150, 235};
const Rgb kBackground{250, 250, 250}, kLabelBox{40, 40, 44}, kLabelText{255, 255, 255};

}  // namespace

std::vector<int> frames_evenly(int frame_count, int count) {
  std::vector<int> frames;
  if (frame_count <= 0 || count <= 0) return frames;
  if (count >= frame_count) {
    for (int f = 0; f < frame_count; ++f) frames.push_back(f);
    return frames;
  }
  if (count == 1) return {0};
  for (int i = 0; i < count; ++i) {
    frames.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (frame_count - 1) / (count - 1))));
  }
  return frames;
}

std::vector<int> frames_every(int frame_count, int step) {
  std::vector<int> frames;
  for (int f = 0; step > 0 && f < frame_count; f += step) frames.push_back(f);
  return frames;
}

int root_body(const engine::Trajectory& t) {
  for (size_t b = 1; b < t.body_count(); ++b) {
    if (t.body_parent[b] == 0) return static_cast<int>(b);
  }
  return 0;
}

Camera cell_camera(const engine::Trajectory& t, const FilmstripOptions& o, int frame, int scale) {
  const int root = root_body(t);
  V3 target{0, 0, o.target_height};
  if (o.follow_root) {
    const float* p = t.pose(frame, o.env, root);
    target = {p[0], p[1], o.target_height};
  } else if (!o.frames.empty()) {
    for (int f : o.frames) {
      const float* p = t.pose(f, o.env, root);
      target.x += p[0] / static_cast<double>(o.frames.size());
      target.y += p[1] / static_cast<double>(o.frames.size());
    }
  }
  return orbit_camera(target, o.distance, o.azimuth_deg, o.elevation_deg, o.cell_width * scale,
                      o.cell_height * scale);
}

std::vector<Shape> frame_shapes(const engine::Trajectory& t, int frame, int env) {
  std::vector<Shape> shapes;
  auto add_skeleton = [&](auto body_pose, bool ghost) {
    for (const auto& g : t.geoms) {
      if (g.type == engine::GeomType::Plane || g.body == 0) continue;  // the floor is drawn separately
      const Pose body = pose_from(body_pose(g.body));
      const float local[7] = {g.pos[0], g.pos[1], g.pos[2], g.quat[0], g.quat[1], g.quat[2], g.quat[3]};
      shapes.push_back({g.type, {g.size[0], g.size[1], g.size[2]}, body.compose(pose_from(local)),
                        ghost ? kGhostColor : rgb_of(g.rgba), ghost});
    }
  };
  add_skeleton([&](int b) { return t.pose(frame, env, b); }, false);
  for (size_t o = 0; o < t.objects.size(); ++o) {
    const auto& object = t.objects[o];
    shapes.push_back({object.type, {object.size[0], object.size[1], object.size[2]},
                      pose_from(t.object_pose(static_cast<int>(o), frame, env)), rgb_of(object.rgba), false});
  }
  for (size_t r = 0; r < t.references.size(); ++r) {
    add_skeleton([&](int b) { return t.reference_pose(static_cast<int>(r), frame, env, b); }, true);
  }
  // Ghosts blend over what is already drawn, so they go last.
  return shapes;
}

Image render_cell(const engine::Trajectory& t, const FilmstripOptions& o, int frame) {
  const int scale = std::max(1, o.supersample);
  const Camera camera = cell_camera(t, o, frame, scale);
  Image image(o.cell_width * scale, o.cell_height * scale, {0, 0, 0});
  draw_floor(image, camera, FloorStyle{});
  for (const Shape& s : frame_shapes(t, frame, o.env)) draw_shape(image, camera, s);
  return downsample(image, scale);
}

std::vector<std::string> cell_label_lines(const engine::Trajectory& t, const FilmstripOptions& o, int index) {
  const int frame = o.frames[index];
  char time[48];
  std::snprintf(time, sizeof(time), "t=%.2f s  #%d", frame * t.frame_dt, frame);
  std::vector<std::string> lines{time};
  std::string text = o.label.empty() ? t.label : o.label;
  if (o.label.empty() && static_cast<size_t>(o.env) < t.env_labels.size() && !t.env_labels[o.env].empty()) {
    text = t.env_labels[o.env];
  }
  if (!text.empty()) lines.push_back(text);
  // Lines that would run past the cell are cut, so a label never spills into the next cell.
  const int fit = (o.cell_width - 2 * kLabelMargin - 4 * kLabelScale + kLabelScale) / (kGlyphAdvance * kLabelScale);
  for (auto& line : lines) {
    if (fit > 0 && static_cast<int>(line.size()) > fit) line.resize(static_cast<size_t>(fit));
  }
  return lines;
}

Image render_filmstrip(const engine::Trajectory& t, const FilmstripOptions& o) {
  if (o.frames.empty()) throw std::invalid_argument("filmstrip: no frames selected (the trajectory has " +
                                                    std::to_string(t.frame_count) + " frames)");
  for (int f : o.frames) {
    if (f < 0 || f >= t.frame_count) {
      throw std::invalid_argument("filmstrip: frame " + std::to_string(f) + " outside 0.." +
                                  std::to_string(t.frame_count - 1));
    }
  }
  if (o.env < 0 || o.env >= t.env_count) {
    throw std::invalid_argument("--env " + std::to_string(o.env) + ": expected 0.." + std::to_string(t.env_count - 1));
  }
  if (o.rows < 1 || o.cols < 1 || static_cast<size_t>(o.rows) * o.cols < o.frames.size()) {
    throw std::invalid_argument("--grid " + std::to_string(o.rows) + "x" + std::to_string(o.cols) + " has fewer cells than the " +
                                std::to_string(o.frames.size()) + " frames selected");
  }
  Image strip(kCellGap + o.cols * (o.cell_width + kCellGap), kCellGap + o.rows * (o.cell_height + kCellGap),
              kBackground);
  for (size_t i = 0; i < o.frames.size(); ++i) {
    Image cell = render_cell(t, o, o.frames[i]);
    if (o.draw_labels) {
      const auto lines = cell_label_lines(t, o, static_cast<int>(i));
      const int line_height = (kGlyphHeight + 3) * kLabelScale;
      int width = 0;
      for (const auto& l : lines) width = std::max(width, text_width(l, kLabelScale));
      fill_rect(cell, kLabelMargin, kLabelMargin, width + 2 * kLabelScale * 2,
                static_cast<int>(lines.size()) * line_height + kLabelScale * 2, kLabelBox);
      for (size_t l = 0; l < lines.size(); ++l) {
        draw_text(cell, kLabelMargin + 2 * kLabelScale, kLabelMargin + 2 * kLabelScale + static_cast<int>(l) * line_height,
                  lines[l], kLabelText, kLabelScale);
      }
    }
    strip.blit(cell, cell_x(o, static_cast<int>(i)), cell_y(o, static_cast<int>(i)));
  }
  return strip;
}

Image render_env_rows(const engine::Trajectory& t, FilmstripOptions o, const std::vector<int>& envs) {
  if (envs.empty()) throw std::invalid_argument("filmstrip: no envs selected");
  o.rows = 1;
  o.cols = static_cast<int>(o.frames.size());
  std::vector<Image> rows;
  for (const int e : envs) {
    o.env = e;
    rows.push_back(render_filmstrip(t, o));  // checks the env and the frames
  }
  // each row carries the gap around it: overlap the gaps between neighbouring rows
  const int row_height = rows[0].height - kCellGap;
  Image figure(rows[0].width, kCellGap + row_height * static_cast<int>(rows.size()), kBackground);
  for (size_t i = 0; i < rows.size(); ++i) figure.blit(rows[i], 0, static_cast<int>(i) * row_height);
  return figure;
}

}  // namespace mpyr::viz
