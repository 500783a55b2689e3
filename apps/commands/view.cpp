// `mpyr view`: writes one self-contained HTML file (the bundled viewer from viewer/dist/viewer.js
// plus every trajectory as base64) that opens from disk in a browser with no server.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/cli.hpp"
#include "engine/trajectory.hpp"

namespace mpyr::apps {
namespace {

std::string read_file(const std::string& path, const std::string& what) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open " + what);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string base64(const std::string& bytes) {
  static const char* kTable = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned a = static_cast<unsigned char>(bytes[i]);
    const unsigned b = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const unsigned c = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const unsigned n = (a << 16) | (b << 8) | c;
    out += kTable[(n >> 18) & 63];
    out += kTable[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kTable[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kTable[n & 63] : '=';
  }
  return out;
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// A "</script" inside the bundle would end the inline script early; "<\/script" means the same
// inside JavaScript strings and regular expressions, the only places it can occur.
std::string inline_script(const std::string& js) {
  std::string out;
  out.reserve(js.size() + 16);
  size_t from = 0;
  for (size_t at = js.find("</script"); at != std::string::npos; at = js.find("</script", at + 1)) {
    out.append(js, from, at + 1 - from);
    out.push_back('\\');
    from = at + 1;
  }
  out.append(js, from, std::string::npos);
  return out;
}

std::string default_viewer_js() {
  if (const char* env = std::getenv("MPYR_VIEWER_JS")) return env;
  return std::string(MPYR_SOURCE_DIR) + "/viewer/dist/viewer.js";
}

struct ViewOptions {
  std::vector<std::string> inputs;
  std::optional<std::string> out;
  std::string viewer_js = default_viewer_js();
  int columns = 0;
};

int view_main(const ViewOptions& o) {
  const auto& inputs = o.inputs;
  const std::string& viewer_js = o.viewer_js;
  const int columns = o.columns;
  const std::string out =
      o.out ? *o.out : std::filesystem::path(inputs[0]).replace_extension(".html").string();

  // Built with append rather than operator+ chains, which trip GCC 12's false -Wrestrict.
  std::string html;
  html.append("<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>MotionPyramid viewer: ");
  html.append(html_escape(std::filesystem::path(inputs[0]).filename().string()));
  html.append("</title>");
  if (columns > 0) {  // the viewer's grid layout: rows of `columns` envs, in argument order
    html.append("<meta name=\"mpyr-columns\" content=\"");
    html.append(std::to_string(columns));
    html.append("\">");
  }
  html.append("</head>\n<body>\n");
  for (const auto& path : inputs) {
    engine::read_trajectory(path);  // refuse damaged input here, with the reader's message
    html.append("<script type=\"application/x-mpyr-trajectory\" data-name=\"");
    html.append(html_escape(std::filesystem::path(path).filename().string()));
    html.append("\">");
    html.append(base64(read_file(path, "trajectory file")));
    html.append("</script>\n");
  }
  const std::string js =
      read_file(viewer_js, "viewer bundle (build it with scripts/build_viewer.sh, or pass --viewer-js FILE)");
  html.append("<script>\n");
  html.append(inline_script(js));
  html.append("\n</script>\n</body></html>\n");

  const std::string temporary = out + ".tmp";
  {
    std::ofstream f(temporary, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(out + ": cannot open for writing");
    f << html;
    if (!f) throw std::runtime_error(out + ": write failed");
  }
  std::filesystem::rename(temporary, out);
  std::printf("%s\n", std::filesystem::absolute(out).string().c_str());
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  cli::add_positionals(app, "TRAJECTORY", o->inputs, 1, 64, "trajectory files");
  cli::default_text(cli::add_optional(app, "out", o->out, "the page written", "FILE.html"),
                    "the first trajectory's name with .html");
  cli::default_text(
      cli::add_int(app, "columns", o->columns, 0, 1000, "lay every env out in rows of N (a grid)"),
      "0: the viewer's own layout");
  cli::add_string(app, "viewer-js", o->viewer_js, "the viewer bundle (scripts/build_viewer.sh)",
                  "FILE");
  return [o](const cli::Invocation&) { return view_main(*o); };
}

const cli::Registrar registrar(
    {"view",
     "write a self-contained HTML viewer of trajectories (opens from disk, no server); "
     "--columns N lays every env of them out in rows of N (grid)",
     setup});

}  // namespace
}  // namespace mpyr::apps
