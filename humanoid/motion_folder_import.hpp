// Many motion files into one motion set: directories walked recursively (AMASS's layout of
// dataset/subject/clip.npz), files imported in parallel, and a file that fails skipped with its
// reason instead of stopping the others.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "humanoid/motion_clip.hpp"
#include "humanoid/motion_import.hpp"

namespace mpyr::humanoid {

// One file to import and the name its clip gets.
struct MotionInput {
  std::string path;
  std::string name;
};

// The .npz and .bvh files (extension in any case) under `dir`, recursively, sorted by path
// (lexicographic, component by component) so the order never depends on the file system. Each is
// named by its path relative to `dir` without the extension, '/'-separated: "ACCAD/Male1/Walk".
// Throws std::filesystem::filesystem_error naming the folder when it cannot be walked.
std::vector<MotionInput> find_motion_files(const std::string& dir);

// An input given as a file: named by its stem, as import_motion_file names it.
MotionInput motion_file_input(const std::string& path);

struct SkippedFile {
  std::string path;
  std::string reason;  // the exception message
};

struct MotionImportResult {
  MotionSet set;                     // the imported clips, in input order
  std::vector<SkippedFile> skipped;  // in input order
  bool ignored_body_shape = false;   // an imported file had AMASS betas or gender
};

// import_motion_file of every input, on up to `threads` OpenMP threads (one file each at a time).
// Results are kept at their input's index, so the set is the same for any thread count. A file
// whose import throws is skipped with the message; an input whose name an earlier input has is
// skipped unread, so clip names stay unique. `progress`, when set, gets the number of files done
// (called by one thread at a time).
MotionImportResult import_motion_files(const std::vector<MotionInput>& inputs,
                                       const SmplSkeleton& smpl, const ImportOptions& options,
                                       int threads, const std::function<void(long)>& progress = {});

// import_motion_files(find_motion_files(dir), ...).
MotionImportResult import_motion_folder(const std::string& dir, const SmplSkeleton& smpl,
                                        const ImportOptions& options, int threads);

// One "path<TAB>reason" line per skipped file; tabs and line breaks inside either become spaces.
std::string skipped_files_tsv(const std::vector<SkippedFile>& skipped);

}  // namespace mpyr::humanoid
