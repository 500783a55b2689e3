// Trajectory file I/O and recording.
#include "engine/trajectory.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mpyr::engine {

namespace {

constexpr char kMagic[8] = {'M', 'P', 'Y', 'R', 'T', 'R', 'A', 'J'};

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}
void put_string(std::string& out, const std::string& s) {
  put<std::uint16_t>(out, static_cast<std::uint16_t>(s.size()));
  out += s;
}

struct Reader {
  const std::string& bytes;
  const std::string& path;
  size_t at = 0;
  void need(size_t n, const char* what) const {
    if (at + n > bytes.size()) {
      throw std::runtime_error(path + ": trajectory file is truncated (reading " + what + " at byte " +
                               std::to_string(at) + ")");
    }
  }
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  std::string get_string(const char* what) {
    const auto n = get<std::uint16_t>(what);
    need(n, what);
    std::string s = bytes.substr(at, n);
    at += n;
    return s;
  }
};

}  // namespace

void write_trajectory(const Trajectory& t, const std::string& path) {
  std::string out(kMagic, sizeof(kMagic));
  put<std::uint32_t>(out, Trajectory::kVersion);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(t.body_name.size()));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(t.geoms.size()));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(t.env_count));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(t.frame_count));
  put<double>(out, t.frame_dt);
  for (size_t b = 0; b < t.body_name.size(); ++b) {
    put_string(out, t.body_name[b]);
    put<std::int32_t>(out, t.body_parent[b]);
  }
  for (const auto& g : t.geoms) {
    put_string(out, g.name);
    put<std::int32_t>(out, g.body);
    put<std::uint8_t>(out, static_cast<std::uint8_t>(g.type));
    for (float x : g.size) put(out, x);
    for (float x : g.pos) put(out, x);
    for (float x : g.quat) put(out, x);
    for (float x : g.rgba) put(out, x);
  }
  out.append(reinterpret_cast<const char*>(t.poses.data()), t.poses.size() * sizeof(float));
  put<std::uint64_t>(out, fnv1a(out));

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
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw std::runtime_error(path + ": not a MotionPyramid trajectory file (bad magic)");
  }
  if (bytes.size() < sizeof(kMagic) + 8) throw std::runtime_error(path + ": trajectory file is truncated");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (fnv1a(bytes.substr(0, bytes.size() - 8)) != stored) {
    throw std::runtime_error(path + ": trajectory checksum mismatch (file corrupt or truncated)");
  }
  const std::string body = bytes.substr(0, bytes.size() - 8);
  Reader r{body, path, sizeof(kMagic)};
  const auto version = r.get<std::uint32_t>("version");
  if (version != Trajectory::kVersion) {
    throw std::runtime_error(path + ": trajectory version " + std::to_string(version) + ", expected " +
                             std::to_string(Trajectory::kVersion));
  }
  Trajectory t;
  const auto nbody = r.get<std::uint32_t>("body count");
  const auto ngeom = r.get<std::uint32_t>("geom count");
  t.env_count = static_cast<int>(r.get<std::uint32_t>("env count"));
  t.frame_count = static_cast<int>(r.get<std::uint32_t>("frame count"));
  t.frame_dt = r.get<double>("frame dt");
  for (std::uint32_t b = 0; b < nbody; ++b) {
    t.body_name.push_back(r.get_string("body name"));
    t.body_parent.push_back(r.get<std::int32_t>("body parent"));
  }
  for (std::uint32_t g = 0; g < ngeom; ++g) {
    TrajectoryGeom geom;
    geom.name = r.get_string("geom name");
    geom.body = r.get<std::int32_t>("geom body");
    geom.type = static_cast<GeomType>(r.get<std::uint8_t>("geom type"));
    for (float& x : geom.size) x = r.get<float>("geom size");
    for (float& x : geom.pos) x = r.get<float>("geom pos");
    for (float& x : geom.quat) x = r.get<float>("geom quat");
    for (float& x : geom.rgba) x = r.get<float>("geom rgba");
    t.geoms.push_back(geom);
  }
  const size_t count = static_cast<size_t>(t.frame_count) * t.env_count * nbody * 7;
  if (body.size() - r.at != count * sizeof(float)) {
    throw std::runtime_error(path + ": trajectory pose block has " + std::to_string(body.size() - r.at) +
                             " bytes, expected " + std::to_string(count * sizeof(float)));
  }
  t.poses.resize(count);
  std::memcpy(t.poses.data(), body.data() + r.at, count * sizeof(float));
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
      for (double x : {p.x, p.y, p.z, q.w, q.x, q.y, q.z}) trajectory_.poses.push_back(static_cast<float>(x));
    }
  }
  trajectory_.frame_count += 1;
}

template void TrajectoryRecorder::capture<float>(const BatchState<float>&);
template void TrajectoryRecorder::capture<double>(const BatchState<double>&);

}  // namespace mpyr::engine
