// Clip lists by name: held-out split files and command-line lists.
#include "humanoid/clip_selection.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {
namespace {

std::string trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

std::string known_clips(const MotionLibrary& library) {
  std::string names;
  for (int c = 0; c < library.clip_count(); ++c) names += (c ? ", " : "") + library.clip(c).name;
  return names;
}

// The index of `name`, or a message saying why it cannot be added to `chosen`.
int resolve(const std::string& name, const MotionLibrary& library, const std::vector<int>& chosen,
            std::string& problem) {
  for (int c = 0; c < library.clip_count(); ++c) {
    if (library.clip(c).name != name) continue;
    if (std::find(chosen.begin(), chosen.end(), c) != chosen.end()) {
      problem = "clip '" + name + "' is listed twice";
      return -1;
    }
    return c;
  }
  problem = "no clip '" + name + "' in the motion set (it has: " + known_clips(library) + ")";
  return -1;
}

}  // namespace

std::vector<int> read_clip_list(const std::string& path, const MotionLibrary& library) {
  std::ifstream in(path);
  if (!in) throw MotionFileError(path, 0, "cannot open the clip list");
  std::vector<int> clips;
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    const std::string name = trim(line.substr(0, line.find('#')));
    if (name.empty()) continue;
    std::string problem;
    const int c = resolve(name, library, clips, problem);
    if (c < 0) throw MotionFileError(path, number, problem);
    clips.push_back(c);
  }
  return clips;
}

std::vector<int> parse_clip_list(const std::string& names, const MotionLibrary& library,
                                 const std::string& what, bool allow_repeats) {
  std::vector<int> clips;
  size_t begin = 0;
  while (begin <= names.size()) {
    const size_t end = std::min(names.find(',', begin), names.size());
    const std::string name = trim(names.substr(begin, end - begin));
    if (name.empty()) throw std::invalid_argument(what + ": empty clip name in '" + names + "'");
    std::string problem;
    const int c = resolve(name, library, allow_repeats ? std::vector<int>{} : clips, problem);
    if (c < 0) throw std::invalid_argument(what + ": " + problem);
    clips.push_back(c);
    begin = end + 1;
  }
  return clips;
}

std::vector<int> complement_clips(const std::vector<int>& clips, int clip_count) {
  std::vector<int> rest;
  for (int c = 0; c < clip_count; ++c)
    if (std::find(clips.begin(), clips.end(), c) == clips.end()) rest.push_back(c);
  return rest;
}

}  // namespace mpyr::humanoid
