// Filmstrip renderer: for a known pose and camera the head, feet, ghost and target land in the
// pixels the camera's projection predicts, the floor and sky meet where the geometry says, labels
// draw pixels, frame selection is as documented, and two renders give byte-identical PNGs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "viz/filmstrip.hpp"
#include "viz/font.hpp"

namespace mpyr::viz {
namespace {

using engine::GeomType;
using engine::Trajectory;

constexpr float kRootHeight = 1.0f;
const V3 kHead{0, 0, 1.7}, kLeftFoot{0, 0.15, 0.05}, kRightFoot{0, -0.15, 0.05};

void push_pose(std::vector<float>& poses, V3 p) {
  for (double v : {p.x, p.y, p.z, 1.0, 0.0, 0.0, 0.0}) poses.push_back(static_cast<float>(v));
}

// World, root at (x, 0, 1) with a torso capsule and a red head sphere 0.7 m above, and two green
// foot boxes on a child body at the world origin; one env; frame f puts the root at x = 0.5 f.
Trajectory stick_figure(int frames) {
  Trajectory t;
  t.frame_dt = 0.5;
  t.body_name = {"world", "root", "feet"};
  t.body_parent = {-1, 0, 1};
  t.geoms.push_back({"floor", 0, GeomType::Plane, {10, 10, 0}, {0, 0, 0}, {1, 0, 0, 0}, {1, 1, 1, 1}});
  t.geoms.push_back({"torso", 1, GeomType::Capsule, {0.12f, 0.3f, 0}, {0, 0, 0.1f}, {1, 0, 0, 0}, {0.2f, 0.3f, 0.9f, 1}});
  t.geoms.push_back({"head", 1, GeomType::Sphere, {0.12f, 0, 0}, {0, 0, 0.7f}, {1, 0, 0, 0}, {0.95f, 0.1f, 0.1f, 1}});
  t.geoms.push_back({"left_foot", 2, GeomType::Box, {0.1f, 0.05f, 0.05f}, {0, 0.15f, 0.05f}, {1, 0, 0, 0}, {0.1f, 0.9f, 0.1f, 1}});
  t.geoms.push_back({"right_foot", 2, GeomType::Box, {0.1f, 0.05f, 0.05f}, {0, -0.15f, 0.05f}, {1, 0, 0, 0}, {0.1f, 0.9f, 0.1f, 1}});
  t.env_count = 1;
  t.frame_count = frames;
  for (int f = 0; f < frames; ++f) {
    push_pose(t.poses, {0, 0, 0});
    push_pose(t.poses, {0.5 * f, 0, kRootHeight});
    push_pose(t.poses, {0.5 * f, 0, 0});
  }
  return t;
}

FilmstripOptions plain_options(std::vector<int> frames) {
  FilmstripOptions o;
  o.frames = std::move(frames);
  o.cols = static_cast<int>(o.frames.size());
  o.supersample = 1;
  o.draw_labels = false;
  o.cell_width = 200;
  o.cell_height = 260;
  return o;
}

Projected project(const Camera& camera, V3 p) {
  const auto projected = camera.project(p);
  EXPECT_TRUE(projected.has_value());
  return projected.value_or(Projected{-1, -1, 0});
}

Rgb pixel(const Image& image, Projected p) {
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  const bool inside = x >= 0 && y >= 0 && x < image.width && y < image.height;
  EXPECT_TRUE(inside) << "point projects outside the image: " << p.x << "," << p.y;
  return inside ? image.at(x, y) : Rgb{0, 0, 0};
}

bool reddish(Rgb c) { return c[0] > c[1] + 60 && c[0] > c[2] + 60; }
bool greenish(Rgb c) { return c[1] > c[0] + 60 && c[1] > c[2] + 60; }
bool is(Rgb c, Rgb want) { return c == want; }

TEST(Filmstrip, HeadAndFeetLandWhereTheProjectionPredicts) {
  const Trajectory t = stick_figure(3);
  for (int frame : {0, 2}) {
    const FilmstripOptions o = plain_options({frame});
    const Image cell = render_cell(t, o, frame);
    const Camera camera = cell_camera(t, o, frame, 1);
    const V3 shift{0.5 * frame, 0, 0};
    const Projected head = project(camera, kHead + shift);
    EXPECT_TRUE(reddish(pixel(cell, head))) << "frame " << frame << " head at " << head.x << "," << head.y;
    EXPECT_TRUE(greenish(pixel(cell, project(camera, kLeftFoot + shift)))) << "frame " << frame;
    EXPECT_TRUE(greenish(pixel(cell, project(camera, kRightFoot + shift)))) << "frame " << frame;
    // The head's silhouette ends where its radius projects: just outside is no longer red.
    const double radius_px = camera.focal_px() * 0.12 / head.depth;
    EXPECT_FALSE(reddish(cell.at(static_cast<int>(head.x + 1.4 * radius_px), static_cast<int>(head.y))));
    EXPECT_FALSE(reddish(cell.at(static_cast<int>(head.x), static_cast<int>(head.y - 1.4 * radius_px))));
    EXPECT_GT(radius_px, 4.0) << "head too small to test";
    // Above the head, nothing but sky.
    EXPECT_TRUE(is(pixel(cell, project(camera, kHead + shift + V3{0, 0, 0.4})), FloorStyle{}.sky));
  }
}

TEST(Filmstrip, FollowingCameraKeepsTheRootInPlaceAndFixedCameraDoesNot) {
  const Trajectory t = stick_figure(3);
  FilmstripOptions follow = plain_options({0, 2});
  const Projected a = project(cell_camera(t, follow, 0, 1), kHead);
  const Projected b = project(cell_camera(t, follow, 2, 1), kHead + V3{1.0, 0, 0});
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
  FilmstripOptions fixed = follow;
  fixed.follow_root = false;
  const Projected c = project(cell_camera(t, fixed, 0, 1), kHead);
  const Projected d = project(cell_camera(t, fixed, 2, 1), kHead + V3{1.0, 0, 0});
  EXPECT_GT(std::abs(c.x - d.x), 10.0);
}

TEST(Filmstrip, FloorLinesAndHorizonAreWhereTheGeometrySays) {
  Trajectory t = stick_figure(1);
  t.geoms.resize(1);  // floor only
  FilmstripOptions o = plain_options({0});
  o.elevation_deg = 0.0;  // eye at target height: the horizon is the middle row
  o.azimuth_deg = 0.0;
  const Camera camera = cell_camera(t, o, 0, 1);
  const Image cell = render_cell(t, o, 0);
  const FloorStyle style;
  const int middle = o.cell_height / 2;
  // Above the horizon: sky. Below the row where the floor is `far` away: floor or grid line.
  const int far_row = static_cast<int>(std::ceil(middle + camera.focal_px() * o.target_height / style.far)) + 1;
  for (int x = 0; x < o.cell_width; x += 7) {
    EXPECT_TRUE(is(cell.at(x, middle - 2), style.sky)) << x;
    for (int y = far_row; y < o.cell_height; y += 11) {
      const Rgb c = cell.at(x, y);
      EXPECT_TRUE(is(c, style.floor) || is(c, style.line)) << x << "," << y;
    }
  }
  // Grid lines y = +-1 m run along the view direction, a few pixels wide: points on them project
  // onto line-coloured pixels, points half-way between lines onto floor.
  for (double x : {-0.5, -1.0, -1.5}) {  // near enough that the 3 cm lines are >= 2 px wide
    EXPECT_TRUE(is(pixel(cell, project(camera, {x, 1.0, 0.0})), style.line)) << x;
    EXPECT_TRUE(is(pixel(cell, project(camera, {x, -1.0, 0.0})), style.line)) << x;
    EXPECT_TRUE(is(pixel(cell, project(camera, {x, 0.5, 0.0})), style.floor)) << x;
    EXPECT_TRUE(is(pixel(cell, project(camera, {x, -0.5, 0.0})), style.floor)) << x;
  }
}

TEST(Filmstrip, GhostAndTargetObjectAreDrawn) {
  Trajectory t = stick_figure(1);
  t.references.push_back({"clip", {}});
  for (V3 p : {V3{0, 0, 0}, V3{0, 1.0, kRootHeight}, V3{0, 1.0, 0}}) push_pose(t.references[0].poses, p);
  t.objects.push_back({"target", GeomType::Sphere, {0.15f, 0, 0}, {1.0f, 0.8f, 0.0f, 1}, {}});
  push_pose(t.objects[0].poses, {0, -1.0, 0.5});
  FilmstripOptions o = plain_options({0});
  o.azimuth_deg = 0.0;  // looking along -x: +y is to the left
  o.distance = 5.0;
  const Image cell = render_cell(t, o, 0);
  const Camera camera = cell_camera(t, o, 0, 1);
  const Rgb ghost_head = pixel(cell, project(camera, kHead + V3{0, 1.0, 0}));
  EXPECT_GT(ghost_head[2], ghost_head[0] + 30) << "ghost head not bluish";
  const Rgb target = pixel(cell, project(camera, {0, -1.0, 0.5}));
  EXPECT_GT(target[0], target[2] + 80) << "target not yellow";
  EXPECT_GT(target[1], target[2] + 60) << "target not yellow";
  EXPECT_TRUE(reddish(pixel(cell, project(camera, kHead)))) << "the ghost must not hide the body";
}

TEST(Filmstrip, LabelsDrawTextInEveryCell) {
  Trajectory t = stick_figure(4);
  t.label = "pd hold";
  FilmstripOptions o = plain_options(frames_evenly(4, 4));
  o.rows = 2;
  o.cols = 2;
  o.draw_labels = true;
  const Image strip = render_filmstrip(t, o);
  EXPECT_EQ(strip.width, kCellGap + 2 * (o.cell_width + kCellGap));
  for (int i = 0; i < 4; ++i) {
    const auto lines = cell_label_lines(t, o, i);
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[1], "pd hold");
    int white = 0;
    const int width = text_width(lines[0], kLabelScale), height = 2 * (kGlyphHeight + 3) * kLabelScale;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width + 8; ++x) {
        white += strip.at(cell_x(o, i) + kLabelMargin + x, cell_y(o, i) + kLabelMargin + y) == Rgb{255, 255, 255};
      }
    }
    EXPECT_GT(white, 100) << "cell " << i;
  }
  EXPECT_EQ(cell_label_lines(t, o, 1)[0], "t=0.50 s  #1");
}

TEST(Filmstrip, FrameSelection) {
  EXPECT_EQ(frames_evenly(120, 4), (std::vector<int>{0, 40, 79, 119}));
  EXPECT_EQ(frames_evenly(3, 8), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(frames_every(10, 3), (std::vector<int>{0, 3, 6, 9}));
  const Trajectory t = stick_figure(5);
  FilmstripOptions o = plain_options({0, 1, 2});
  o.cols = 2;
  EXPECT_THROW(render_filmstrip(t, o), std::invalid_argument);  // 1x2 grid for 3 frames
  o = plain_options({7});
  EXPECT_THROW(render_filmstrip(t, o), std::invalid_argument);  // frame out of range
}

TEST(Filmstrip, TwoRendersGiveIdenticalPngBytes) {
  const Trajectory t = stick_figure(3);
  FilmstripOptions o = plain_options({0, 1, 2});
  o.supersample = 2;
  o.draw_labels = true;
  const std::string dir = ::testing::TempDir() + "/mpyr_viz_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  auto bytes_of = [&](const FilmstripOptions& options, const std::string& name) {
    write_png(render_filmstrip(t, options), dir + "/" + name);
    std::ifstream f(dir + "/" + name, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  };
  const std::string first = bytes_of(o, "a.png"), second = bytes_of(o, "b.png");
  EXPECT_GT(first.size(), 1000u);
  EXPECT_EQ(first, second);
  FilmstripOptions other = o;
  other.frames = {2, 1, 0};
  EXPECT_NE(bytes_of(other, "c.png"), first);
  const Image back = read_png(dir + "/a.png");
  EXPECT_EQ(back.rgb, render_filmstrip(t, o).rgb);
}

// The probes' figure: one row per env, each row the env's own filmstrip, stacked with one gap
// between rows; a second env in another pose draws a different row.
TEST(Filmstrip, EnvRowsStackEachEnvsOwnStrip) {
  Trajectory t = stick_figure(3);
  t.env_count = 2;
  std::vector<float> poses;
  for (int f = 0; f < 3; ++f)
    for (int e = 0; e < 2; ++e)
      for (int b = 0; b < 3; ++b) {  // env 1's root (torso and head) 0.3 m lower than env 0's
        const float* p = t.poses.data() + (static_cast<size_t>(f) * 3 + b) * 7;
        for (int k = 0; k < 7; ++k) poses.push_back(p[k] - (e == 1 && k == 2 && b == 1 ? 0.3f : 0.0f));
      }
  t.poses = poses;
  FilmstripOptions o = plain_options({0, 1, 2});
  o.follow_root = false;
  const Image rows = render_env_rows(t, o, {0, 1});
  FilmstripOptions single = o;
  single.env = 0;
  const Image first = render_filmstrip(t, single);
  single.env = 1;
  const Image second = render_filmstrip(t, single);
  ASSERT_EQ(rows.width, first.width);
  ASSERT_EQ(rows.height, 2 * first.height - kCellGap);
  const int row_height = first.height - kCellGap;
  int differing = 0;
  for (int y = 0; y < first.height; ++y)
    for (int x = 0; x < first.width; ++x) {
      EXPECT_EQ(rows.at(x, y + row_height), second.at(x, y)) << x << "," << y;
      if (y + kCellGap < row_height) {
        EXPECT_EQ(rows.at(x, y), first.at(x, y)) << x << "," << y;
      }
      differing += first.at(x, y) != second.at(x, y);
    }
  EXPECT_GT(differing, 1000);
  EXPECT_THROW(render_env_rows(t, o, {}), std::invalid_argument);
  EXPECT_THROW(render_env_rows(t, o, {0, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace mpyr::viz
