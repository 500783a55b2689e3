// `mpyr render`: draws a filmstrip PNG (a grid of frames with labels) of one env of a trajectory
// with the software renderer in viz/.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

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

struct RenderOptions {
  std::vector<std::string> trajectory;
  std::optional<std::string> out, grid;
  int frames = 0, every = 0;  // 0: not given
  std::string camera = "follow";
  viz::FilmstripOptions filmstrip;
};

int render_main(RenderOptions& o) {
  const auto& out = o.out;
  const long frames = o.frames;
  const long every = o.every;
  const auto& grid = o.grid;
  viz::FilmstripOptions& options = o.filmstrip;
  options.follow_root = o.camera == "follow";
  if (!out) throw cli::UsageError("render: --out FILE.png is required");
  if (frames > 0 && every > 0) throw cli::UsageError("render: give --frames N or --every K, not both");

  const std::string& path = o.trajectory[0];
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

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  viz::FilmstripOptions& options = o->filmstrip;
  cli::add_positionals(app, "TRAJECTORY", o->trajectory, 1, 1, "the trajectory file");
  cli::add_optional(app, "out", o->out, "the PNG written", "FILE.png");
  cli::default_text(cli::add_int(app, "frames", o->frames, 1, 4096, "frames spread evenly"),
                    "8, or the --grid's cells");
  cli::default_text(cli::add_int(app, "every", o->every, 1, 1 << 24, "every K-th frame instead"),
                    "off");
  cli::default_text(cli::add_optional(app, "grid", o->grid, "rows and columns of cells", "RxC"),
                    "4 or 6 columns");
  cli::add_int(app, "env", options.env, 0, 1 << 20, "the env drawn");
  cli::add_int(app, "width", options.cell_width, 32, 4096, "cell width in pixels");
  cli::add_int(app, "height", options.cell_height, 32, 4096, "cell height in pixels");
  cli::add_int(app, "supersample", options.supersample, 1, 4, "samples per pixel along each axis");
  cli::add_choice(app, "camera", o->camera, {"follow", "fixed"},
                  "a camera that follows the root, or a fixed one");
  cli::add_number(app, "distance", options.distance, 0.5, 100.0, "camera distance in metres");
  cli::add_number(app, "azimuth", options.azimuth_deg, -360.0, 360.0, "camera azimuth in degrees");
  cli::add_number(app, "elevation", options.elevation_deg, -89.0, 89.0,
                  "camera elevation in degrees");
  cli::default_text(
      cli::add_string(app, "label", options.label, "drawn under the time in every cell", "TEXT"),
      "the trajectory's");
  return [o](const cli::Invocation&) { return render_main(*o); };
}

const cli::Registrar registrar({"render",
                                "draw a filmstrip PNG of a trajectory (software renderer, no GPU)",
                                setup});

}  // namespace
}  // namespace mpyr::apps
