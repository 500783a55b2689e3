// Whole-file writes for the export formats (zip archives, ONNX models): the bytes go to a sibling
// temp file that is renamed over the target, so a failed write never leaves a half file under
// the real name. Errors are std::runtime_error naming the path and the reason.
#pragma once

#include <filesystem>
#include <string_view>

namespace mpyr::nn {

void write_binary_file(const std::filesystem::path& path, std::string_view bytes);

}  // namespace mpyr::nn
