// Filmstrips: a grid of frames of one env of a trajectory, one cell per frame, each with a label
// (time and optional text), the figure style of the paper's traversal and transition figures.
#pragma once

#include <string>
#include <vector>

#include "engine/trajectory.hpp"
#include "viz/camera.hpp"
#include "viz/image.hpp"
#include "viz/raster.hpp"

namespace mpyr::viz {

struct FilmstripOptions {
  std::vector<int> frames;  // frame indices, one cell each, in order
  int rows = 1, cols = 1;   // grid; rows * cols >= frames.size()
  int env = 0;
  int cell_width = 256, cell_height = 320;  // pixels per cell
  int supersample = 2;                      // rendered at this factor and box-filtered
  bool follow_root = true;                  // false: one camera for all cells, aimed at the mean root position
  double distance = 3.6, azimuth_deg = -60.0, elevation_deg = 10.0, target_height = 0.85;  // m, deg, deg, m
  std::string label;                        // drawn under the time in every cell; empty = the trajectory's
  bool draw_labels = true;
};

constexpr int kCellGap = 4;  // pixels between cells and around the grid
constexpr int kLabelScale = 2;
constexpr int kLabelMargin = 4;  // pixels from the cell's top-left corner to the label box

// `count` frames spread evenly from the first to the last (both included).
std::vector<int> frames_evenly(int frame_count, int count);
// Every `step`-th frame from 0.
std::vector<int> frames_every(int frame_count, int step);

// Index of the body whose pose the camera follows: the first child of the world.
int root_body(const engine::Trajectory& trajectory);
// The camera of the cell showing `frame`, at cell resolution times `scale`.
Camera cell_camera(const engine::Trajectory& trajectory, const FilmstripOptions& options, int frame, int scale);
// Shapes of one frame of one env: the skeleton's geoms, the extra objects and, as ghosts, the references.
std::vector<Shape> frame_shapes(const engine::Trajectory& trajectory, int frame, int env);
// Renders one cell (no label) at cell resolution.
Image render_cell(const engine::Trajectory& trajectory, const FilmstripOptions& options, int frame);
// Top-left pixel of cell `index` in the filmstrip.
inline int cell_x(const FilmstripOptions& o, int index) { return kCellGap + (index % o.cols) * (o.cell_width + kCellGap); }
inline int cell_y(const FilmstripOptions& o, int index) { return kCellGap + (index / o.cols) * (o.cell_height + kCellGap); }
// Text of the labels of cell `index` (first line: time).
std::vector<std::string> cell_label_lines(const engine::Trajectory& trajectory, const FilmstripOptions& options,
                                          int index);
// Throws std::invalid_argument naming the option that does not fit the trajectory.
Image render_filmstrip(const engine::Trajectory& trajectory, const FilmstripOptions& options);
// One filmstrip row per env of `envs` (options.frames for each; options.env, rows and cols are
// set per row), stacked top to bottom: the probes' figures, an env per alpha, cell or segment.
// Throws std::invalid_argument for no envs or an env outside the trajectory.
Image render_env_rows(const engine::Trajectory& trajectory, FilmstripOptions options,
                      const std::vector<int>& envs);

}  // namespace mpyr::viz
