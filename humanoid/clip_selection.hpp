// Named subsets of a motion library's clips: a held-out split file (one clip name per line, '#'
// starts a comment) or a comma-separated list, resolved to clip indices with errors that name the
// file, the line and the clips the library has.
#pragma once

#include <string>
#include <vector>

#include "humanoid/motion_library.hpp"

namespace mpyr::humanoid {

// Clip indices, in the file's order, of the names in `path`. Throws MotionFileError (file, line)
// for an unknown or repeated name, and for a file that cannot be read.
std::vector<int> read_clip_list(const std::string& path, const MotionLibrary& library);
// The same for "name,name,..." (a command-line list); `what` names the option in messages.
// allow_repeats: a name may come again (a sequence of clips rather than a set).
std::vector<int> parse_clip_list(const std::string& names, const MotionLibrary& library,
                                 const std::string& what, bool allow_repeats = false);
// Every clip index not in `clips`, ascending.
std::vector<int> complement_clips(const std::vector<int>& clips, int clip_count);

}  // namespace mpyr::humanoid
