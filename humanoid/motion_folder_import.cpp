// Folder import: collection is sequential and sorted, only the per-file import runs in parallel,
// and every result lands in its own slot, so the output never depends on the schedule.
#include "humanoid/motion_folder_import.hpp"

#include <omp.h>

#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>

namespace mpyr::humanoid {

namespace {

namespace fs = std::filesystem;

bool is_motion_extension(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".npz" || extension == ".bvh";
}

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return text;
}

struct Outcome {
  std::optional<MotionClip> clip;
  std::string error;
  bool ignored_body_shape = false;
};

}  // namespace

std::vector<MotionInput> find_motion_files(const std::string& dir) {
  fs::path root = fs::path(dir).lexically_normal();
  if (!root.has_filename() && root.has_parent_path() && root != root.root_path())
    root = root.parent_path();
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file() && is_motion_extension(entry.path())) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<MotionInput> inputs;
  for (const fs::path& file : files) {
    const fs::path relative = file.lexically_relative(root);
    inputs.push_back({file.string(), (relative.parent_path() / relative.stem()).generic_string()});
  }
  return inputs;
}

MotionInput motion_file_input(const std::string& path) {
  return {path, fs::path(path).stem().string()};
}

MotionImportResult import_motion_files(const std::vector<MotionInput>& inputs,
                                       const SmplSkeleton& smpl, const ImportOptions& options,
                                       int threads, const std::function<void(long)>& progress) {
  const long count = static_cast<long>(inputs.size());
  std::vector<Outcome> outcomes(inputs.size());
  std::vector<char> todo(inputs.size(), 1);
  std::map<std::string, std::string> owner;  // clip name -> path of the first input with it
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto [at, fresh] = owner.emplace(inputs[i].name, inputs[i].path);
    if (fresh) continue;
    todo[i] = 0;
    outcomes[i].error = "clip name '" + inputs[i].name + "' is already taken by " + at->second;
  }
  long done = 0;
  const int team = static_cast<int>(std::clamp<long>(threads, 1, std::max<long>(count, 1)));
#pragma omp parallel for num_threads(team) schedule(dynamic, 1)
  for (long i = 0; i < count; ++i) {
    Outcome& outcome = outcomes[static_cast<std::size_t>(i)];
    if (todo[static_cast<std::size_t>(i)]) {
      const MotionInput& input = inputs[static_cast<std::size_t>(i)];
      try {
        ImportReport report;
        MotionClip clip = import_motion_file(input.path, smpl, options, &report);
        clip.name = input.name;
        outcome.clip = std::move(clip);
        outcome.ignored_body_shape = report.ignored_body_shape;
      } catch (const std::exception& error) {
        outcome.error = error.what();
      } catch (...) {
        outcome.error = "unknown error";
      }
    }
#pragma omp critical(mpyr_motion_import_progress)
    {
      ++done;
      if (progress) progress(done);
    }
  }
  MotionImportResult result;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    Outcome& outcome = outcomes[i];
    if (outcome.clip) {
      result.set.clips.push_back(std::move(*outcome.clip));
      result.ignored_body_shape = result.ignored_body_shape || outcome.ignored_body_shape;
    } else {
      result.skipped.push_back({inputs[i].path, std::move(outcome.error)});
    }
  }
  return result;
}

MotionImportResult import_motion_folder(const std::string& dir, const SmplSkeleton& smpl,
                                        const ImportOptions& options, int threads) {
  return import_motion_files(find_motion_files(dir), smpl, options, threads);
}

std::string skipped_files_tsv(const std::vector<SkippedFile>& skipped) {
  std::string text;
  for (const SkippedFile& file : skipped)
    text += one_line(file.path) + '\t' + one_line(file.reason) + '\n';
  return text;
}

}  // namespace mpyr::humanoid
