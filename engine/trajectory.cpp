// Trajectory file I/O (versions 1 and 2) and recording.
#include "engine/trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace mpyr::engine {

namespace {

constexpr char kMagic[8] = {'M', 'P', 'Y', 'R', 'T', 'R', 'A', 'J'};
constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;
// Version-1 files written before the basis was corrected used it with its last digit dropped;
// they are still accepted so old recordings stay readable.
constexpr std::uint64_t kLegacyV1OffsetBasis = 1469598103934665603ull;

std::uint64_t fnv1a(const char* data, size_t size, std::uint64_t basis) {
  std::uint64_t h = basis;
  for (size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}
void put_string(std::string& out, const std::string& s, const std::string& path) {
  if (s.size() > std::numeric_limits<std::uint16_t>::max()) {
    throw std::runtime_error(path + ": string '" + s.substr(0, 40) +
                             "...' is longer than 65535 bytes");
  }
  put<std::uint16_t>(out, static_cast<std::uint16_t>(s.size()));
  out += s;
}
void put_floats(std::string& out, const std::vector<float>& values) {
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
}

// n0 * n1 * ... with saturation, so absurd counts in a damaged header fail the size check
// instead of wrapping around.
size_t checked_product(std::initializer_list<size_t> factors) {
  size_t product = 1;
  for (size_t f : factors) {
    if (f != 0 && product > std::numeric_limits<size_t>::max() / f)
      return std::numeric_limits<size_t>::max();
    product *= f;
  }
  return product;
}

struct Reader {
  const std::string& bytes;
  size_t end;          // the checksum starts here
  std::string prefix;  // "path: version N trajectory" once the version is known
  size_t at = 0;
  void need(size_t n, const std::string& what) const {
    if (n > end - at) {
      throw std::runtime_error(prefix + " is truncated (reading " + what + " at byte " +
                               std::to_string(at) + ": " + std::to_string(n) + " bytes expected, " +
                               std::to_string(end - at) + " left)");
    }
  }
  template <class T>
  T get(const std::string& what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  std::string get_string(const std::string& what) {
    const auto n = get<std::uint16_t>(what + " length");
    need(n, what);
    std::string s = bytes.substr(at, n);
    at += n;
    return s;
  }
  std::vector<float> get_floats(size_t count, const std::string& what) {
    need(checked_product({count, sizeof(float)}), what);
    std::vector<float> values(count);
    if (count > 0) std::memcpy(values.data(), bytes.data() + at, count * sizeof(float));
    at += count * sizeof(float);
    return values;
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error(prefix + ": " + problem);
  }
};

void check_size(const std::string& where, const std::string& part, size_t have, size_t expected) {
  if (have != expected) {
    throw std::runtime_error(where + ": " + part + " has " + std::to_string(have) +
                             " values, expected " + std::to_string(expected));
  }
}

GeomType geom_type_from(std::uint8_t code, const Reader& r, const std::string& what,
                        bool allow_plane) {
  if (code > static_cast<std::uint8_t>(GeomType::Box) || (!allow_plane && code == 0)) {
    r.fail(what + " type " + std::to_string(code) + ", expected " +
           (allow_plane ? "0..3" : "1..3") + " (plane, sphere, capsule, box)");
  }
  return static_cast<GeomType>(code);
}

}  // namespace

int Trajectory::find_channel(const std::string& name) const {
  for (size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].name == name) return static_cast<int>(c);
  }
  return -1;
}

void validate_trajectory(const Trajectory& t, const std::string& where) {
  if (t.env_count < 0 || t.frame_count < 0)
    throw std::runtime_error(where + ": negative env or frame count");
  if (t.body_parent.size() != t.body_name.size()) {
    check_size(where, "body_parent", t.body_parent.size(), t.body_name.size());
  }
  const size_t per_frame = static_cast<size_t>(t.frame_count) * t.env_count;
  check_size(where, "poses", t.poses.size(), per_frame * t.body_count() * 7);
  for (const auto& g : t.geoms) {
    if (g.body < 0 || static_cast<size_t>(g.body) >= t.body_count()) {
      throw std::runtime_error(where + ": geom '" + g.name + "' is on body " +
                               std::to_string(g.body) + ", expected 0.." +
                               std::to_string(t.body_count() - 1));
    }
  }
  if (!t.env_labels.empty())
    check_size(where, "env_labels", t.env_labels.size(), static_cast<size_t>(t.env_count));
  for (const auto& o : t.objects) {
    if (o.type == GeomType::Plane)
      throw std::runtime_error(where + ": object '" + o.name + "' is a plane");
    check_size(where, "object '" + o.name + "' poses", o.poses.size(), per_frame * 7);
  }
  for (const auto& c : t.channels)
    check_size(where, "channel '" + c.name + "' values", c.values.size(), per_frame);
  for (const auto& r : t.references) {
    check_size(where, "reference '" + r.name + "' poses", r.poses.size(),
               per_frame * t.body_count() * 7);
  }
}

void write_trajectory(const Trajectory& t, const std::string& path) {
  validate_trajectory(t, path);
  const std::uint32_t version = t.uses_version2() ? 2 : 1;
  std::string out(kMagic, sizeof(kMagic));
  put<std::uint32_t>(out, version);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(t.body_name.size()));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(t.geoms.size()));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(t.env_count));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(t.frame_count));
  put<double>(out, t.frame_dt);
  for (size_t b = 0; b < t.body_name.size(); ++b) {
    put_string(out, t.body_name[b], path);
    put<std::int32_t>(out, t.body_parent[b]);
  }
  for (const auto& g : t.geoms) {
    put_string(out, g.name, path);
    put<std::int32_t>(out, g.body);
    put<std::uint8_t>(out, static_cast<std::uint8_t>(g.type));
    for (float x : g.size) put(out, x);
    for (float x : g.pos) put(out, x);
    for (float x : g.quat) put(out, x);
    for (float x : g.rgba) put(out, x);
  }
  put_floats(out, t.poses);
  if (version == 2) {
    put_string(out, t.label, path);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(t.env_labels.size()));
    for (const auto& l : t.env_labels) put_string(out, l, path);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(t.objects.size()));
    for (const auto& o : t.objects) {
      put_string(out, o.name, path);
      put<std::uint8_t>(out, static_cast<std::uint8_t>(o.type));
      for (float x : o.size) put(out, x);
      for (float x : o.rgba) put(out, x);
      put_floats(out, o.poses);
    }
    put<std::uint32_t>(out, static_cast<std::uint32_t>(t.channels.size()));
    for (const auto& c : t.channels) {
      put_string(out, c.name, path);
      put_floats(out, c.values);
    }
    put<std::uint32_t>(out, static_cast<std::uint32_t>(t.references.size()));
    for (const auto& r : t.references) {
      put_string(out, r.name, path);
      put_floats(out, r.poses);
    }
  }
  put<std::uint64_t>(out, fnv1a(out.data(), out.size(), kFnvOffsetBasis));

  const std::string temporary = path + ".tmp";
  {
    std::ofstream f(temporary, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(path + ": cannot open for writing");
    f.write(out.data(), static_cast<std::streamsize>(out.size()));
    if (!f) throw std::runtime_error(path + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot rename temporary file: " + ec.message());
}

Trajectory read_trajectory(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open trajectory file");
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return parse_trajectory(bytes, path);
}

Trajectory parse_trajectory(const std::string& bytes, const std::string& path) {
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw std::runtime_error(path + ": not a MotionPyramid trajectory file (bad magic)");
  }
  if (bytes.size() < sizeof(kMagic) + 4 + 8)
    throw std::runtime_error(path + ": trajectory file is truncated");
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + sizeof(kMagic), 4);
  std::uint64_t stored;
  const size_t end = bytes.size() - 8;
  std::memcpy(&stored, bytes.data() + end, 8);
  const bool checksum_ok =
      fnv1a(bytes.data(), end, kFnvOffsetBasis) == stored ||
      (version == 1 && fnv1a(bytes.data(), end, kLegacyV1OffsetBasis) == stored);
  if (!checksum_ok)
    throw std::runtime_error(path + ": trajectory checksum mismatch (file corrupt or truncated)");
  if (version != 1 && version != 2) {
    throw std::runtime_error(path + ": trajectory version " + std::to_string(version) +
                             ", expected 1 or 2");
  }
  Reader r{bytes, end, path + ": version " + std::to_string(version) + " trajectory",
           sizeof(kMagic) + 4};
  Trajectory t;
  const auto nbody = r.get<std::uint32_t>("body count");
  const auto ngeom = r.get<std::uint32_t>("geom count");
  t.env_count = static_cast<int>(r.get<std::uint32_t>("env count"));
  t.frame_count = static_cast<int>(r.get<std::uint32_t>("frame count"));
  if (t.env_count < 0 || t.frame_count < 0) r.fail("env or frame count above 2^31");
  t.frame_dt = r.get<double>("frame dt");
  if (!std::isfinite(t.frame_dt) || t.frame_dt < 0)
    r.fail("frame dt " + std::to_string(t.frame_dt) + ", expected >= 0");
  for (std::uint32_t b = 0; b < nbody; ++b) {
    t.body_name.push_back(r.get_string("body name"));
    t.body_parent.push_back(r.get<std::int32_t>("body parent"));
  }
  // Checked after the whole table so a wrong body count reads as the truncation it causes.
  for (std::uint32_t b = 0; b < nbody; ++b) {
    if (t.body_parent[b] < -1 || t.body_parent[b] >= static_cast<int>(b)) {
      r.fail("body " + std::to_string(b) + " has parent " + std::to_string(t.body_parent[b]) +
             ", expected -1.." + std::to_string(static_cast<int>(b) - 1));
    }
  }
  for (std::uint32_t g = 0; g < ngeom; ++g) {
    TrajectoryGeom geom;
    geom.name = r.get_string("geom name");
    geom.body = r.get<std::int32_t>("geom body");
    if (geom.body < 0 || static_cast<std::uint32_t>(geom.body) >= nbody) {
      r.fail("geom '" + geom.name + "' is on body " + std::to_string(geom.body) + ", expected 0.." +
             std::to_string(static_cast<long>(nbody) - 1));
    }
    geom.type =
        geom_type_from(r.get<std::uint8_t>("geom type"), r, "geom '" + geom.name + "'", true);
    for (float& x : geom.size) x = r.get<float>("geom size");
    for (float& x : geom.pos) x = r.get<float>("geom pos");
    for (float& x : geom.quat) x = r.get<float>("geom quat");
    for (float& x : geom.rgba) x = r.get<float>("geom rgba");
    t.geoms.push_back(geom);
  }
  const size_t frame_env =
      checked_product({static_cast<size_t>(t.frame_count), static_cast<size_t>(t.env_count)});
  const size_t count = checked_product({frame_env, nbody, 7});
  if (version == 1) {
    // Version 1 ends with the poses, so their size is fixed by the file length.
    const size_t expected_bytes = checked_product({count, sizeof(float)});
    if (end - r.at != expected_bytes) {
      throw std::runtime_error(path + ": trajectory pose block has " + std::to_string(end - r.at) +
                               " bytes, expected " + std::to_string(expected_bytes));
    }
    t.poses = r.get_floats(count, "poses");
    return t;
  }
  t.poses = r.get_floats(count, "poses");
  t.label = r.get_string("trajectory label");
  const auto nlabel = r.get<std::uint32_t>("env label count");
  if (nlabel != 0 && nlabel != static_cast<std::uint32_t>(t.env_count)) {
    r.fail("env label count " + std::to_string(nlabel) + ", expected 0 or the env count " +
           std::to_string(t.env_count));
  }
  for (std::uint32_t e = 0; e < nlabel; ++e) t.env_labels.push_back(r.get_string("env label"));
  const auto nobject = r.get<std::uint32_t>("object count");
  for (std::uint32_t o = 0; o < nobject; ++o) {
    TrajectoryObject object;
    object.name = r.get_string("object name");
    object.type = geom_type_from(r.get<std::uint8_t>("object type"), r,
                                 "object '" + object.name + "'", false);
    for (float& x : object.size) x = r.get<float>("object size");
    for (float& x : object.rgba) x = r.get<float>("object rgba");
    object.poses =
        r.get_floats(checked_product({frame_env, 7}), "object '" + object.name + "' poses");
    t.objects.push_back(std::move(object));
  }
  const auto nchannel = r.get<std::uint32_t>("channel count");
  for (std::uint32_t c = 0; c < nchannel; ++c) {
    TrajectoryChannel channel;
    channel.name = r.get_string("channel name");
    channel.values = r.get_floats(frame_env, "channel '" + channel.name + "' values");
    t.channels.push_back(std::move(channel));
  }
  const auto nreference = r.get<std::uint32_t>("reference count");
  for (std::uint32_t k = 0; k < nreference; ++k) {
    TrajectoryReference reference;
    reference.name = r.get_string("reference name");
    reference.poses = r.get_floats(count, "reference '" + reference.name + "' poses");
    t.references.push_back(std::move(reference));
  }
  if (r.at != end) {
    r.fail(std::to_string(end - r.at) +
           " unexpected bytes after the last reference (expected the checksum)");
  }
  return t;
}

TrajectoryRecorder::TrajectoryRecorder(const Model& model, int env_count, double frame_dt)
    : model_(model), layout_(TreeLayout::build(model)) {
  kin_.resize(model);
  trajectory_.frame_dt = frame_dt;
  trajectory_.env_count = env_count;
  trajectory_.body_name = model.body_name;
  trajectory_.body_parent = model.body_parent;
  for (int g = 0; g < model.ngeom(); ++g) {
    TrajectoryGeom geom;
    geom.name = model.geom_name[g];
    geom.body = model.geom_body[g];
    geom.type = model.geom_type[g];
    for (int k = 0; k < 3; ++k) geom.size[k] = static_cast<float>(model.geom_size[g][k]);
    for (int k = 0; k < 3; ++k) geom.pos[k] = static_cast<float>(model.geom_pos[g][k]);
    for (int k = 0; k < 4; ++k) geom.quat[k] = static_cast<float>(model.geom_quat[g][k]);
    geom.rgba = model.geom_rgba[g];
    trajectory_.geoms.push_back(geom);
  }
}

template <class Real>
void TrajectoryRecorder::capture(const BatchState<Real>& state) {
  std::vector<double> qpos(model_.nq);
  for (int e = 0; e < trajectory_.env_count; ++e) {
    for (int i = 0; i < model_.nq; ++i) qpos[i] = state.q(i, e);
    forward_kinematics(model_, layout_, qpos.data(), kin_);
    for (int b = 0; b < model_.nbody(); ++b) {
      const auto& p = kin_.body_pos[b];
      const auto& q = kin_.body_quat[b];
      for (double x : {p.x, p.y, p.z, q.w, q.x, q.y, q.z})
        trajectory_.poses.push_back(static_cast<float>(x));
    }
  }
  trajectory_.frame_count += 1;
}

void TrajectoryRecorder::capture_channel(const std::string& name, std::span<const float> per_env) {
  if (per_env.size() != static_cast<size_t>(trajectory_.env_count)) {
    throw std::invalid_argument(
        "TrajectoryRecorder: channel '" + name + "' got " + std::to_string(per_env.size()) +
        " values, expected one per recorded env (" + std::to_string(trajectory_.env_count) + ")");
  }
  int c = trajectory_.find_channel(name);
  if (c < 0) {
    trajectory_.channels.push_back({name, {}});
    c = static_cast<int>(trajectory_.channels.size()) - 1;
  }
  auto& values = trajectory_.channels[c].values;
  values.insert(values.end(), per_env.begin(), per_env.end());
}

void TrajectoryRecorder::capture_reference(const std::string& name, std::span<const float> poses) {
  const size_t per_frame =
      static_cast<size_t>(trajectory_.env_count) * trajectory_.body_count() * 7;
  if (poses.size() != per_frame) {
    throw std::invalid_argument("TrajectoryRecorder::capture_reference('" + name + "'): expected " +
                                std::to_string(per_frame) + " values, got " +
                                std::to_string(poses.size()));
  }
  TrajectoryReference* track = nullptr;
  for (auto& r : trajectory_.references)
    if (r.name == name) track = &r;
  if (!track) {
    trajectory_.references.push_back({name, {}});
    track = &trajectory_.references.back();
  }
  track->poses.insert(track->poses.end(), poses.begin(), poses.end());
}

void TrajectoryRecorder::capture_object(const std::string& name, GeomType type,
                                        std::array<float, 3> size, std::array<float, 4> rgba,
                                        std::span<const float> poses) {
  const size_t per_frame = static_cast<size_t>(trajectory_.env_count) * 7;
  if (poses.size() != per_frame)
    throw std::invalid_argument("TrajectoryRecorder::capture_object('" + name + "'): expected " +
                                std::to_string(per_frame) + " values, got " +
                                std::to_string(poses.size()));
  TrajectoryObject* object = nullptr;
  for (auto& o : trajectory_.objects)
    if (o.name == name) object = &o;
  if (!object) {
    trajectory_.objects.push_back({name, type, size, rgba, {}});
    object = &trajectory_.objects.back();
  } else if (object->type != type || object->size != size) {
    throw std::invalid_argument("TrajectoryRecorder::capture_object('" + name +
                                "'): another shape than the object was created with");
  }
  object->poses.insert(object->poses.end(), poses.begin(), poses.end());
}

template void TrajectoryRecorder::capture<float>(const BatchState<float>&);
template void TrajectoryRecorder::capture<double>(const BatchState<double>&);

}  // namespace mpyr::engine
