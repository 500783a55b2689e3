// `mpyr render`: draws a filmstrip PNG (a grid of frames with labels) of one env of a trajectory
// with the software renderer in viz/.
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <tuple>
#include <string>

#include "apps/cli.hpp"
#include "engine/trajectory.hpp"
#include "viz/filmstrip.hpp"

namespace mpyr::apps {
namespace {

// "RxC" -> rows, cols.
std::pair<int, int> parse_grid(const std::string& text) {
  int rows = 0, cols = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &rows, &x, &cols, &extra) != 3 || (x != 'x' && x != 'X') || rows < 1 ||
      cols < 1 || rows > 64 || cols > 64) {
    throw cli::UsageError("--grid '" + text + "': expected ROWSxCOLS, e.g. 2x4 (1..64 each)");
  }
  return {rows, cols};
}

int render_main(cli::Args& args) {
  const auto out = args.get_optional("out");
  const long frames = args.get_int("frames", 0, 1, 4096);
  const long every = args.get_int("every", 0, 1, 1 << 24);
  const auto grid = args.get_optional("grid");
  viz::FilmstripOptions options;
  options.env = static_cast<int>(args.get_int("env", 0, 0, 1 << 20));
  options.cell_width = static_cast<int>(args.get_int("width", 256, 32, 4096));
  options.cell_height = static_cast<int>(args.get_int("height", 320, 32, 4096));
  options.supersample = static_cast<int>(args.get_int("supersample", 2, 1, 4));
  options.follow_root = args.get_choice("camera", "follow", {"follow", "fixed"}) == "follow";
  options.distance = args.get_double("distance", options.distance, 0.5, 100.0);
  options.azimuth_deg = args.get_double("azimuth", options.azimuth_deg, -360.0, 360.0);
  options.elevation_deg = args.get_double("elevation", options.elevation_deg, -89.0, 89.0);
  options.label = args.get_string("label", "");
  args.finish(1, 1);
  if (!out) throw cli::UsageError("render: --out FILE.png is required");
  if (frames > 0 && every > 0) throw cli::UsageError("render: give --frames N or --every K, not both");

  const std::string path = args.positional()[0];
  const engine::Trajectory trajectory = engine::read_trajectory(path);
  if (options.env >= trajectory.env_count) {
    throw cli::UsageError("--env " + std::to_string(options.env) + ": " + path + " has " +
                          std::to_string(trajectory.env_count) + " envs (0.." + std::to_string(trajectory.env_count - 1) + ")");
  }
  if (trajectory.frame_count == 0) throw std::runtime_error(path + ": trajectory has no frames to render");

  int rows = 0, cols = 0;
  if (grid) std::tie(rows, cols) = parse_grid(*grid);
  if (every > 0) {
    options.frames = viz::frames_every(trajectory.frame_count, static_cast<int>(every));
  } else {
    const int count = frames > 0 ? static_cast<int>(frames) : grid ? rows * cols : 8;
    options.frames = viz::frames_evenly(trajectory.frame_count, count);
  }
  const int n = static_cast<int>(options.frames.size());
  if (!grid) {
    cols = std::min(n, n == 8 ? 4 : 6);
    rows = (n + cols - 1) / cols;
  } else if (rows * cols < n) {
    throw cli::UsageError("--grid " + *grid + " has " + std::to_string(rows * cols) + " cells, but " +
                          std::to_string(n) + " frames are selected; use a larger grid or fewer --frames");
  }
  options.rows = rows;
  options.cols = cols;

  const viz::Image image = viz::render_filmstrip(trajectory, options);
  viz::write_png(image, *out);
  std::printf("filmstrip %s (%d frames, %dx%d cells, %dx%d px)\n", out->c_str(), n, rows, cols, image.width,
              image.height);
  return 0;
}

const cli::Registrar registrar({"render",
                                "TRAJECTORY --out FILE.png [--frames N | --every K] [--grid RxC] [--env E] "
                                "[--width W --height H (per cell)] [--camera follow|fixed] [--distance M] "
                                "[--azimuth DEG] [--elevation DEG] [--label TEXT] [--supersample S]",
                                "draw a filmstrip PNG of a trajectory (software renderer, no GPU)", render_main});

}  // namespace
}  // namespace mpyr::apps
