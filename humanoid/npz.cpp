// AMASS reader: picks the arrays it needs out of the .npz (other members such as `gender` or
// `dmpls` are never decoded), then checks shapes, frame counts and finiteness.
#include "humanoid/npz.hpp"

#include <cmath>

#include "humanoid/file_io.hpp"
#include "humanoid/motion_file_error.hpp"

namespace mpyr::humanoid {

namespace {

const ZipEntry* find_array(const ZipArchive& archive, std::string_view key) {
  const std::string with_suffix = std::string(key) + ".npy";
  if (const ZipEntry* entry = archive.find(with_suffix)) return entry;
  return archive.find(key);
}

std::string list_entries(const ZipArchive& archive) {
  std::string names;
  for (std::size_t i = 0; i < archive.entries().size() && i < 12; ++i)
    names += (i ? ", " : "") + quote_input(archive.entries()[i].name, 60);
  if (archive.entries().size() > 12) names += ", ...";
  return names.empty() ? "no entries" : "entries " + names;
}

std::string shape_string(const std::vector<std::int64_t>& shape) {
  std::string out = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) out += (i ? ", " : "") + std::to_string(shape[i]);
  return out + (shape.size() == 1 ? ",)" : ")");
}

void require_finite(const NpyArray& array, const std::string& file, const std::string& key) {
  for (std::size_t i = 0; i < array.data.size(); ++i)
    if (!std::isfinite(array.data[i]))
      throw MotionFileError(file, 0, "entry '" + key + "': expected finite values, found " + std::to_string(array.data[i]) +
                                         " at flat index " + std::to_string(i));
}

}  // namespace

bool has_npz_array(const ZipArchive& archive, std::string_view key) { return find_array(archive, key) != nullptr; }

NpyArray read_npz_array(const ZipArchive& archive, std::string_view key, const NpzLimits& limits) {
  const ZipEntry* entry = find_array(archive, key);
  if (entry == nullptr)
    throw MotionFileError(archive.source(), 0, "expected an array '" + std::string(key) + "' (entry '" + std::string(key) +
                                                   ".npy'), found " + list_entries(archive));
  const std::vector<unsigned char> bytes = archive.extract(*entry, limits.max_entry_bytes);
  return parse_npy(bytes, archive.source(), "entry '" + entry->name + "'");
}

AmassMotion parse_amass_npz(std::vector<unsigned char> bytes, const std::string& source, const NpzLimits& limits) {
  const ZipArchive archive(std::move(bytes), source);
  const auto fail = [&](const std::string& detail) { throw MotionFileError(source, 0, detail); };

  AmassMotion motion;
  motion.source = source;
  const NpyArray poses = read_npz_array(archive, "poses", limits);
  if (poses.shape.size() != 2 || (poses.shape[1] != 72 && poses.shape[1] != 156 && poses.shape[1] != 165))
    fail("entry 'poses': expected shape (frames, 72) for SMPL, (frames, 156) for SMPL-H or (frames, 165) for SMPL-X, found " +
         shape_string(poses.shape));
  if (poses.shape[0] < 1 || poses.shape[0] > limits.max_frames)
    fail("entry 'poses': expected 1 to " + std::to_string(limits.max_frames) + " frames, found " + std::to_string(poses.shape[0]));
  require_finite(poses, source, "poses");
  motion.frame_count = static_cast<int>(poses.shape[0]);
  motion.pose_width = static_cast<int>(poses.shape[1]);
  motion.poses = poses.data;

  const NpyArray trans = read_npz_array(archive, "trans", limits);
  if (trans.shape.size() != 2 || trans.shape[0] != poses.shape[0] || trans.shape[1] != 3)
    fail("entry 'trans': expected shape (" + std::to_string(motion.frame_count) + ", 3) to match 'poses', found " +
         shape_string(trans.shape));
  require_finite(trans, source, "trans");
  motion.trans = trans.data;

  // AMASS SMPL+H files say `mocap_framerate`; its SMPL-X release says `mocap_frame_rate`.
  const char* rate_key = has_npz_array(archive, "mocap_framerate") || !has_npz_array(archive, "mocap_frame_rate")
                             ? "mocap_framerate"
                             : "mocap_frame_rate";
  const NpyArray rate = read_npz_array(archive, rate_key, limits);
  if (rate.element_count() != 1 || rate.shape.size() > 1)
    fail(std::string("entry '") + rate_key + "': expected a scalar (shape () or (1,)), found shape " + shape_string(rate.shape));
  if (!(rate.data[0] > 0.0) || !(rate.data[0] <= 10000.0))
    fail(std::string("entry '") + rate_key + "': expected a frame rate in (0, 10000] Hz, found " + std::to_string(rate.data[0]));
  motion.mocap_framerate = rate.data[0];

  if (has_npz_array(archive, "betas")) {
    const NpyArray betas = read_npz_array(archive, "betas", limits);
    const bool row = betas.shape.size() == 1 || (betas.shape.size() == 2 && betas.shape[0] == 1);
    if (!row || betas.element_count() > 512)
      fail("entry 'betas': expected shape (count,) or (1, count) with count <= 512, found " + shape_string(betas.shape));
    require_finite(betas, source, "betas");
    motion.betas = betas.data;
  }
  motion.has_gender = has_npz_array(archive, "gender");
  return motion;
}

AmassMotion load_amass_npz(const std::string& path, const NpzLimits& limits) {
  return parse_amass_npz(read_file_bytes(path, limits.max_file_bytes), path, limits);
}

}  // namespace mpyr::humanoid
