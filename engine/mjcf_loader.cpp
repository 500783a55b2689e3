// MJCF loader (see mjcf_loader.hpp and docs/mjcf.md). Follows MuJoCo 2.2.2's own reader: sections
// are read in a fixed order whatever their order in the file, default classes are copied and then
// overridden attribute by attribute, and bodies, joints and geoms are numbered depth-first so that
// every array lines up index for index with the mjModel of the same file.
#include "engine/mjcf_loader.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "engine/mass_properties.hpp"

namespace mpyr::engine {

namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

constexpr double kDegreesToRadians = std::numbers::pi / 180.0;
constexpr double kMinMassOrInertia = 1e-15;  // MuJoCo's mjMINVAL

std::string format_message(const std::string& file, int line, const std::string& problem) {
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line);
  return text + ": " + problem;
}

// ---------------------------------------------------------------------------------------------
// Parsed element specifications. Default classes hold one of each; an element starts as a copy of
// its class and overrides what it sets, which is how MuJoCo resolves defaults.

enum class Limited { False, True, Auto };

struct Orientation {
  enum class Kind { None, Quat, AxisAngle, Euler } kind = Kind::None;
  std::array<double, 4> values{};
};

struct JointSpec {
  JointType type = JointType::Hinge;
  Vec3d pos{0, 0, 0};
  Vec3d axis{0, 0, 1};
  Limited limited = Limited::Auto;
  std::array<double, 2> range{0, 0};
  bool range_defined = false;
  double armature = 0.0, damping = 0.0, stiffness = 0.0;
  std::vector<double> user;
};

struct GeomSpec {
  GeomType type = GeomType::Sphere;
  Vec3d size{0, 0, 0};
  Vec3d pos{0, 0, 0};
  Orientation orientation;
  std::optional<std::array<double, 6>> fromto;
  double density = 1000.0;
  std::optional<double> mass;
  Vec3d friction{1.0, 0.005, 0.0001};
  int contype = 1, conaffinity = 1, condim = 3;
  double margin = 0.0;
  std::array<float, 4> rgba{0.5f, 0.5f, 0.5f, 1.0f};
};

struct MotorSpec {
  double gear = 1.0;
};

struct DefaultClass {
  JointSpec joint;
  GeomSpec geom;
  MotorSpec motor;
};

enum class InertiaFromGeom { False, True, Auto };

struct CompilerOptions {
  bool angle_in_degrees = true;
  InertiaFromGeom inertia_from_geom = InertiaFromGeom::Auto;
  bool autolimits = false;
  std::string euler_sequence = "xyz";
};

// ---------------------------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(std::string file_name) : file_(std::move(file_name)) {}

  Model read(const tinyxml2::XMLDocument& doc);

 private:
  // ---- error reporting ----
  static std::string describe(const XMLElement* e) {
    std::string text = std::string("<") + e->Name();
    if (const char* n = e->Attribute("name")) text += std::string(" name=\"") + n + "\"";
    return text + ">";
  }
  [[noreturn]] void fail(const XMLElement* e, const std::string& problem) const {
    throw MjcfError(file_, e->GetLineNum(), describe(e) + ": " + problem);
  }
  [[noreturn]] void fail_attribute(const XMLElement* e, const char* attribute,
                                   const std::string& problem) const {
    const XMLAttribute* a = e->FindAttribute(attribute);
    const int line = a ? a->GetLineNum() : e->GetLineNum();
    throw MjcfError(file_, line, describe(e) + ": attribute '" + attribute + "': " + problem);
  }

  // ---- attribute parsing ----
  void check_attributes(const XMLElement* e, std::initializer_list<std::string_view> allowed) const;
  std::vector<double> numbers(const XMLElement* e, const char* attribute, size_t min_count,
                              size_t max_count) const;
  Vec3d vec3(const XMLElement* e, const char* attribute) const {
    const auto v = numbers(e, attribute, 3, 3);
    return {v[0], v[1], v[2]};
  }
  double number(const XMLElement* e, const char* attribute) const {
    return numbers(e, attribute, 1, 1)[0];
  }
  int integer(const XMLElement* e, const char* attribute) const;
  std::string keyword(const XMLElement* e, const char* attribute,
                      std::initializer_list<std::string_view> choices) const;
  void read_orientation(const XMLElement* e, Orientation& orientation) const;
  Quatd orientation_quat(const XMLElement* e, const Orientation& orientation) const;

  // ---- sections ----
  void read_compiler(const XMLElement* e);
  void read_option(const XMLElement* e);
  void read_size(const XMLElement* e);
  void read_default(const XMLElement* e, const DefaultClass& parent, bool top_level);
  void read_asset(const XMLElement* e);
  void read_worldbody(const XMLElement* e);
  void read_body(const XMLElement* e, int parent, const std::string& inherited_class);
  void read_contact(const XMLElement* e);
  void read_actuator(const XMLElement* e);
  void read_sensor(const XMLElement* e);

  void apply_joint_attributes(const XMLElement* e, JointSpec& joint) const;
  void apply_geom_attributes(const XMLElement* e, GeomSpec& geom) const;
  void apply_motor_attributes(const XMLElement* e, MotorSpec& motor) const;
  const DefaultClass& class_for(const XMLElement* e, const std::string& inherited_class) const;

  void add_joint(const XMLElement* e, int body, const JointSpec& spec, const std::string& name);
  MassElement add_geom(const XMLElement* e, int body, const GeomSpec& spec);
  void check_unique_names(const std::vector<std::string>& names, const std::vector<int>& lines,
                          const char* what) const;
  void check_moving_bodies_have_mass() const;

  std::string file_;
  CompilerOptions compiler_;
  std::map<std::string, DefaultClass> classes_;
  Model model_;
  std::vector<int> body_line_, joint_line_, geom_line_, actuator_line_;
};

void Reader::check_attributes(const XMLElement* e,
                              std::initializer_list<std::string_view> allowed) const {
  for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    if (std::find(allowed.begin(), allowed.end(), std::string_view(a->Name())) != allowed.end()) {
      continue;
    }
    std::string list;
    for (std::string_view name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
    fail_attribute(
        e, a->Name(),
        "unsupported attribute (supported here: " + (list.empty() ? "none" : list) + ")");
  }
}

std::vector<double> Reader::numbers(const XMLElement* e, const char* attribute, size_t min_count,
                                    size_t max_count) const {
  const char* text = e->Attribute(attribute);
  std::vector<double> values;
  const std::string_view all(text ? text : "");
  size_t i = 0;
  while (i < all.size()) {
    while (i < all.size() && std::isspace(static_cast<unsigned char>(all[i]))) ++i;
    if (i == all.size()) break;
    size_t end = i;
    while (end < all.size() && !std::isspace(static_cast<unsigned char>(all[end]))) ++end;
    std::string_view token = all.substr(i, end - i);
    std::string_view digits = token;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);  // from_chars rejects '+'
    double value = 0.0;
    const auto [stop, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || stop != digits.data() + digits.size() || !std::isfinite(value)) {
      fail_attribute(e, attribute,
                     "bad number '" + std::string(token) + "' in \"" + std::string(all) + "\"");
    }
    values.push_back(value);
    i = end;
  }
  if (values.size() < min_count || values.size() > max_count) {
    std::string expected = min_count == max_count
                               ? std::to_string(min_count)
                               : std::to_string(min_count) + " to " + std::to_string(max_count);
    if (max_count == SIZE_MAX) expected = "at least " + std::to_string(min_count);
    fail_attribute(e, attribute,
                   "expected " + expected + " number(s), got " + std::to_string(values.size()) +
                       " in \"" + std::string(all) + "\"");
  }
  return values;
}

int Reader::integer(const XMLElement* e, const char* attribute) const {
  std::string_view text(e->Attribute(attribute));
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())))
    text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
    text.remove_suffix(1);
  int value = 0;
  const auto [stop, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || stop != text.data() + text.size()) {
    fail_attribute(e, attribute, "expected an integer, got \"" + std::string(text) + "\"");
  }
  return value;
}

std::string Reader::keyword(const XMLElement* e, const char* attribute,
                            std::initializer_list<std::string_view> choices) const {
  const std::string text = e->Attribute(attribute);
  for (std::string_view c : choices)
    if (text == c) return text;
  std::string list;
  for (std::string_view c : choices) list += (list.empty() ? "" : ", ") + std::string(c);
  fail_attribute(e, attribute, "expected one of " + list + ", got \"" + text + "\"");
}

void Reader::read_orientation(const XMLElement* e, Orientation& orientation) const {
  int given = 0;
  Orientation parsed;
  if (e->Attribute("quat")) {
    ++given;
    parsed.kind = Orientation::Kind::Quat;
    const auto v = numbers(e, "quat", 4, 4);
    std::copy(v.begin(), v.end(), parsed.values.begin());
  }
  if (e->Attribute("axisangle")) {
    ++given;
    parsed.kind = Orientation::Kind::AxisAngle;
    const auto v = numbers(e, "axisangle", 4, 4);
    std::copy(v.begin(), v.end(), parsed.values.begin());
  }
  if (e->Attribute("euler")) {
    ++given;
    parsed.kind = Orientation::Kind::Euler;
    const auto v = numbers(e, "euler", 3, 3);
    std::copy(v.begin(), v.end(), parsed.values.begin());
  }
  if (given > 1) fail(e, "give at most one of quat, axisangle and euler");
  // An element's own orientation replaces its default class's, whichever form either uses.
  if (given == 1) orientation = parsed;
}

Quatd Reader::orientation_quat(const XMLElement* e, const Orientation& orientation) const {
  const auto& v = orientation.values;
  const double angle_scale = compiler_.angle_in_degrees ? kDegreesToRadians : 1.0;
  switch (orientation.kind) {
    case Orientation::Kind::None:
      return {1, 0, 0, 0};
    case Orientation::Kind::Quat: {
      const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
      if (norm < 1e-10) fail(e, "quaternion has zero norm");
      return {v[0] / norm, v[1] / norm, v[2] / norm, v[3] / norm};
    }
    case Orientation::Kind::AxisAngle: {
      const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if (norm < 1e-10) fail(e, "axisangle has a zero axis");
      const double half = 0.5 * v[3] * angle_scale;
      const double s = std::sin(half) / norm;
      return {std::cos(half), v[0] * s, v[1] * s, v[2] * s};
    }
    case Orientation::Kind::Euler: {
      // Lower-case axes rotate with the frame (post-multiply), upper-case are fixed (pre-multiply).
      Quatd q{1, 0, 0, 0};
      for (int i = 0; i < 3; ++i) {
        const double half = 0.5 * v[i] * angle_scale;
        Quatd r{std::cos(half), 0, 0, 0};
        const char axis = compiler_.euler_sequence[i];
        r[1 + (std::tolower(axis) - 'x')] = std::sin(half);
        const bool moving_axes = std::islower(axis) != 0;
        const Quatd& a = moving_axes ? q : r;
        const Quatd& b = moving_axes ? r : q;
        q = {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
             a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
             a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
             a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
      }
      return q;
    }
  }
  return {1, 0, 0, 0};
}

// ---------------------------------------------------------------------------------------------

Model Reader::read(const tinyxml2::XMLDocument& doc) {
  const XMLElement* root = doc.RootElement();
  if (!root) throw MjcfError(file_, 1, "no root element (expected <mujoco>)");
  if (std::string_view(root->Name()) != "mujoco") {
    fail(root, "the root element must be <mujoco>");
  }
  check_attributes(root, {"model"});
  model_.name = root->Attribute("model") ? root->Attribute("model") : "MuJoCo Model";
  model_.source_path = file_;

  static const std::set<std::string_view> supported_sections = {
      "compiler",  "option",  "size",     "default", "asset",
      "worldbody", "contact", "actuator", "sensor",  "visual"};
  int top_level_defaults = 0, worldbodies = 0;
  for (const XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (!supported_sections.count(c->Name())) {
      fail(c,
           "unsupported element in <mujoco> (supported: compiler, option, size, default, "
           "asset, worldbody, contact, actuator, sensor, visual)");
    }
    if (std::string_view(c->Name()) == "default" && ++top_level_defaults > 1) {
      fail(c, "only one top-level <default> is supported; nest classes inside it");
    }
    // A second <worldbody> would interleave world geoms with the first one's bodies.
    if (std::string_view(c->Name()) == "worldbody" && ++worldbodies > 1) {
      fail(c, "only one <worldbody> is supported; put every body and world geom in it");
    }
  }

  // MuJoCo reads the sections in this order regardless of their order in the file, so that, e.g.,
  // compiler angle units and default classes apply to everything.
  auto each = [&](const char* section, auto&& read_one) {
    for (const XMLElement* c = root->FirstChildElement(section); c;
         c = c->NextSiblingElement(section)) {
      read_one(c);
    }
  };
  each("compiler", [&](const XMLElement* c) { read_compiler(c); });
  each("option", [&](const XMLElement* c) { read_option(c); });
  each("size", [&](const XMLElement* c) { read_size(c); });
  classes_["main"] = DefaultClass{};
  each("default", [&](const XMLElement* c) { read_default(c, DefaultClass{}, true); });
  each("asset", [&](const XMLElement* c) { read_asset(c); });
  // <visual> only configures rendering; nothing in it affects the model.

  model_.body_name.push_back("world");
  model_.body_parent.push_back(-1);
  model_.body_pos.push_back({0, 0, 0});
  model_.body_quat.push_back({1, 0, 0, 0});
  model_.body_mass.push_back(0.0);
  model_.body_com.push_back({0, 0, 0});
  model_.body_inertia.push_back(Mat3d{});
  body_line_.push_back(0);
  each("worldbody", [&](const XMLElement* c) { read_worldbody(c); });
  each("contact", [&](const XMLElement* c) { read_contact(c); });
  each("actuator", [&](const XMLElement* c) { read_actuator(c); });
  each("sensor", [&](const XMLElement* c) { read_sensor(c); });

  check_unique_names(model_.body_name, body_line_, "body");
  check_unique_names(model_.joint_name, joint_line_, "joint");
  check_unique_names(model_.geom_name, geom_line_, "geom");
  check_unique_names(model_.actuator_name, actuator_line_, "actuator");

  // What the model's own checks refuse is still an error of this file.
  try {
    model_.finalize();
  } catch (const MjcfError&) {
    throw;
  } catch (const std::runtime_error& error) {
    std::string problem = error.what();  // "<file>: model: ..."
    if (problem.rfind(file_ + ": ", 0) == 0) problem.erase(0, file_.size() + 2);
    throw MjcfError(file_, 0, problem);
  }
  check_moving_bodies_have_mass();
  return std::move(model_);
}

void Reader::read_compiler(const XMLElement* e) {
  check_attributes(e, {"coordinate", "angle", "inertiafromgeom", "autolimits", "eulerseq"});
  if (e->Attribute("coordinate") && keyword(e, "coordinate", {"local", "global"}) == "global") {
    fail_attribute(e, "coordinate", "coordinate=\"global\" is not supported; use \"local\"");
  }
  if (e->Attribute("angle")) {
    compiler_.angle_in_degrees = keyword(e, "angle", {"degree", "radian"}) == "degree";
  }
  if (e->Attribute("inertiafromgeom")) {
    const std::string v = keyword(e, "inertiafromgeom", {"true", "false", "auto"});
    compiler_.inertia_from_geom = v == "true"    ? InertiaFromGeom::True
                                  : v == "false" ? InertiaFromGeom::False
                                                 : InertiaFromGeom::Auto;
  }
  if (e->Attribute("autolimits")) {
    compiler_.autolimits = keyword(e, "autolimits", {"true", "false"}) == "true";
  }
  if (const char* seq = e->Attribute("eulerseq")) {
    const std::string s = seq;
    const bool valid = s.size() == 3 && std::all_of(s.begin(), s.end(), [](char c) {
                         return std::string_view("xyzXYZ").find(c) != std::string_view::npos;
                       });
    if (!valid)
      fail_attribute(e, "eulerseq", "expected three of x, y, z, X, Y, Z, got \"" + s + "\"");
    compiler_.euler_sequence = s;
  }
  if (e->FirstChildElement()) fail(e->FirstChildElement(), "unsupported element in <compiler>");
}

void Reader::read_option(const XMLElement* e) {
  check_attributes(e, {"timestep", "gravity"});
  if (e->Attribute("timestep")) {
    model_.timestep = number(e, "timestep");
    if (!(model_.timestep > 0.0)) fail_attribute(e, "timestep", "must be positive");
    model_.timestep_from_file = true;
  }
  if (e->Attribute("gravity")) model_.gravity = vec3(e, "gravity");
  if (e->FirstChildElement()) fail(e->FirstChildElement(), "unsupported element in <option>");
}

void Reader::read_size(const XMLElement* e) {
  // Buffer sizes of MuJoCo's solver; our contact slots are fixed by the engine, so these two
  // are accepted and ignored.
  check_attributes(e, {"njmax", "nconmax"});
  if (e->Attribute("njmax")) integer(e, "njmax");
  if (e->Attribute("nconmax")) integer(e, "nconmax");
  if (e->FirstChildElement()) fail(e->FirstChildElement(), "unsupported element in <size>");
}

void Reader::read_default(const XMLElement* e, const DefaultClass& parent, bool top_level) {
  check_attributes(e, {"class"});
  std::string name = "main";
  if (const char* c = e->Attribute("class")) {
    name = c;
  } else if (!top_level) {
    fail(e, "a nested <default> needs a class attribute");
  }
  if (top_level && name != "main") {
    fail_attribute(e, "class", "the top-level default class is always \"main\"");
  }
  if (!top_level && classes_.count(name))
    fail_attribute(e, "class", "class \"" + name + "\" is defined twice");
  DefaultClass own = parent;
  std::set<std::string_view> seen;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string_view kind = c->Name();
    if (kind != "default" && !seen.insert(kind).second) {
      fail(c, "a default class can hold only one <" + std::string(kind) + ">");
    }
    if (kind == "joint") {
      apply_joint_attributes(c, own.joint);
    } else if (kind == "geom") {
      apply_geom_attributes(c, own.geom);
    } else if (kind == "motor") {
      apply_motor_attributes(c, own.motor);
    } else if (kind == "default" || kind == "material" || kind == "camera" || kind == "light") {
      // nested classes are read once this class is complete; visual defaults are ignored
    } else {
      fail(c, "unsupported element in <default> (supported: joint, geom, motor, default)");
    }
  }
  classes_[name] = own;
  for (const XMLElement* c = e->FirstChildElement("default"); c;
       c = c->NextSiblingElement("default")) {
    read_default(c, own, false);
  }
}

void Reader::read_asset(const XMLElement* e) {
  check_attributes(e, {});
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string_view kind = c->Name();
    // Textures and materials only colour the rendering.
    if (kind == "texture" || kind == "material") continue;
    fail(c, "unsupported asset (only texture and material are accepted, and ignored)");
  }
}

const DefaultClass& Reader::class_for(const XMLElement* e,
                                      const std::string& inherited_class) const {
  std::string name = inherited_class;
  if (const char* c = e->Attribute("class")) name = c;
  const auto it = classes_.find(name);
  if (it == classes_.end()) {
    fail_attribute(e, e->Attribute("class") ? "class" : "childclass",
                   "unknown default class \"" + name + "\"");
  }
  return it->second;
}

void Reader::apply_joint_attributes(const XMLElement* e, JointSpec& joint) const {
  const bool in_default = std::string_view(e->Parent()->ToElement()->Name()) == "default";
  if (in_default) {
    check_attributes(
        e, {"type", "pos", "axis", "limited", "range", "armature", "damping", "stiffness", "user"});
  } else {
    check_attributes(e, {"name", "class", "type", "pos", "axis", "limited", "range", "armature",
                         "damping", "stiffness", "user"});
  }
  if (e->Attribute("type")) {
    const std::string type = e->Attribute("type");
    if (type == "hinge") {
      joint.type = JointType::Hinge;
    } else if (type == "ball") {
      joint.type = JointType::Ball;
    } else if (type == "free") {
      joint.type = JointType::Free;
    } else if (type == "slide") {
      fail_attribute(e, "type",
                     "joint type \"slide\" is not supported (supported: hinge, ball, free)");
    } else {
      fail_attribute(e, "type",
                     "unknown joint type \"" + type + "\" (supported: hinge, ball, free)");
    }
  }
  if (e->Attribute("pos")) joint.pos = vec3(e, "pos");
  if (e->Attribute("axis")) joint.axis = vec3(e, "axis");
  if (e->Attribute("limited")) {
    const std::string v = keyword(e, "limited", {"true", "false", "auto"});
    joint.limited = v == "true" ? Limited::True : v == "false" ? Limited::False : Limited::Auto;
  }
  if (e->Attribute("range")) {
    const auto v = numbers(e, "range", 2, 2);
    joint.range = {v[0], v[1]};
    joint.range_defined = true;
  }
  if (e->Attribute("armature")) joint.armature = number(e, "armature");
  if (e->Attribute("damping")) joint.damping = number(e, "damping");
  if (e->Attribute("stiffness")) joint.stiffness = number(e, "stiffness");
  if (e->Attribute("user")) joint.user = numbers(e, "user", 0, SIZE_MAX);
}

void Reader::apply_geom_attributes(const XMLElement* e, GeomSpec& geom) const {
  const bool in_default = std::string_view(e->Parent()->ToElement()->Name()) == "default";
  // `material` only selects rendering colours and textures: accepted and ignored.
  if (in_default) {
    check_attributes(
        e, {"type", "size", "pos", "quat", "axisangle", "euler", "fromto", "density", "mass",
            "friction", "contype", "conaffinity", "condim", "margin", "rgba", "material"});
  } else {
    check_attributes(e, {"name", "class", "type", "size", "pos", "quat", "axisangle", "euler",
                         "fromto", "density", "mass", "friction", "contype", "conaffinity",
                         "condim", "margin", "rgba", "material"});
  }
  if (e->Attribute("type")) {
    const std::string type = e->Attribute("type");
    if (type == "plane") {
      geom.type = GeomType::Plane;
    } else if (type == "sphere") {
      geom.type = GeomType::Sphere;
    } else if (type == "capsule") {
      geom.type = GeomType::Capsule;
    } else if (type == "box") {
      geom.type = GeomType::Box;
    } else if (type == "mesh" || type == "hfield" || type == "cylinder" || type == "ellipsoid") {
      fail_attribute(
          e, "type",
          "geom type \"" + type + "\" is not supported (supported: plane, sphere, capsule, box)");
    } else {
      fail_attribute(e, "type",
                     "unknown geom type \"" + type + "\" (supported: plane, sphere, capsule, box)");
    }
  }
  if (e->Attribute("size")) {
    // Like MuJoCo, a shorter size leaves the remaining entries as they were.
    const auto v = numbers(e, "size", 1, 3);
    for (size_t k = 0; k < v.size(); ++k) geom.size[k] = v[k];
  }
  if (e->Attribute("pos")) geom.pos = vec3(e, "pos");
  read_orientation(e, geom.orientation);
  if (e->Attribute("fromto")) {
    const auto v = numbers(e, "fromto", 6, 6);
    geom.fromto = std::array<double, 6>{v[0], v[1], v[2], v[3], v[4], v[5]};
  }
  if (e->Attribute("density")) geom.density = number(e, "density");
  if (e->Attribute("mass")) geom.mass = number(e, "mass");
  if (e->Attribute("friction")) {
    const auto v = numbers(e, "friction", 1, 3);
    for (size_t k = 0; k < v.size(); ++k) geom.friction[k] = v[k];
  }
  if (e->Attribute("contype")) geom.contype = integer(e, "contype");
  if (e->Attribute("conaffinity")) geom.conaffinity = integer(e, "conaffinity");
  if (e->Attribute("condim")) {
    geom.condim = integer(e, "condim");
    if (geom.condim != 1 && geom.condim != 3 && geom.condim != 4 && geom.condim != 6) {
      fail_attribute(e, "condim", "expected 1, 3, 4 or 6, got " + std::to_string(geom.condim));
    }
    if (geom.condim == 4 || geom.condim == 6) {
      fail_attribute(e, "condim",
                     std::to_string(geom.condim) +
                         " (torsional or rolling friction) is not simulated; contacts are "
                         "frictionless (1) or have sliding friction (3)");
    }
  }
  if (e->Attribute("margin")) geom.margin = number(e, "margin");
  if (e->Attribute("rgba")) {
    const auto v = numbers(e, "rgba", 4, 4);
    for (int k = 0; k < 4; ++k) geom.rgba[k] = static_cast<float>(v[k]);
  }
}

void Reader::apply_motor_attributes(const XMLElement* e, MotorSpec& motor) const {
  const bool in_default = std::string_view(e->Parent()->ToElement()->Name()) == "default";
  if (in_default) {
    check_attributes(e, {"gear"});
  } else {
    check_attributes(e, {"name", "class", "joint", "gear"});
  }
  if (e->Attribute("gear")) {
    // MuJoCo's gear has six entries; a joint transmission only uses the first.
    const auto v = numbers(e, "gear", 1, 6);
    motor.gear = v[0];
  }
}

// ---------------------------------------------------------------------------------------------

void Reader::read_worldbody(const XMLElement* e) {
  check_attributes(e, {});
  std::vector<const XMLElement*> children;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string_view kind = c->Name();
    if (kind == "geom") {
      GeomSpec spec = class_for(c, "main").geom;
      apply_geom_attributes(c, spec);
      add_geom(c, 0, spec);  // the world is static: its geoms carry no mass into the model
    } else if (kind == "body") {
      children.push_back(c);
    } else if (kind == "joint" || kind == "freejoint") {
      fail(c, "the world body cannot have joints");
    } else if (kind == "inertial") {
      fail(c, "the world body cannot have an inertial");
    } else if (kind == "light" || kind == "camera") {
      // rendering only
    } else {
      fail(c,
           "unsupported element in <worldbody> (supported: body, geom; light and camera are "
           "ignored)");
    }
  }
  for (const XMLElement* c : children) read_body(c, 0, "main");
}

void Reader::read_body(const XMLElement* e, int parent, const std::string& inherited_class) {
  check_attributes(e, {"name", "childclass", "pos", "quat", "axisangle", "euler"});
  std::string child_class = inherited_class;
  if (const char* c = e->Attribute("childclass")) {
    child_class = c;
    if (!classes_.count(child_class)) {
      fail_attribute(e, "childclass", "unknown default class \"" + child_class + "\"");
    }
  }
  const int id = model_.nbody();
  model_.body_name.push_back(e->Attribute("name") ? e->Attribute("name") : "");
  model_.body_parent.push_back(parent);
  model_.body_pos.push_back(e->Attribute("pos") ? vec3(e, "pos") : Vec3d{0, 0, 0});
  Orientation orientation;
  read_orientation(e, orientation);
  model_.body_quat.push_back(orientation_quat(e, orientation));
  body_line_.push_back(e->GetLineNum());

  // Own joints and geoms come first, child bodies after, whatever their order in the file:
  // MuJoCo numbers a body's joints and geoms before those of its descendants.
  std::vector<const XMLElement*> children;
  std::vector<MassElement> geom_masses;
  const XMLElement* inertial = nullptr;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string_view kind = c->Name();
    if (kind == "joint") {
      JointSpec spec = class_for(c, child_class).joint;
      apply_joint_attributes(c, spec);
      add_joint(c, id, spec, c->Attribute("name") ? c->Attribute("name") : "");
    } else if (kind == "freejoint") {
      // MuJoCo creates free joints without defaults.
      check_attributes(c, {"name"});
      JointSpec spec;
      spec.type = JointType::Free;
      add_joint(c, id, spec, c->Attribute("name") ? c->Attribute("name") : "");
    } else if (kind == "geom") {
      GeomSpec spec = class_for(c, child_class).geom;
      apply_geom_attributes(c, spec);
      geom_masses.push_back(add_geom(c, id, spec));
    } else if (kind == "inertial") {
      if (inertial) fail(c, "a body can have only one <inertial>");
      inertial = c;
    } else if (kind == "body") {
      children.push_back(c);
    } else if (kind == "light" || kind == "camera") {
      // rendering only
    } else {
      fail(c,
           "unsupported element in <body> (supported: body, joint, freejoint, geom, inertial; "
           "light and camera are ignored)");
    }
  }

  BodyMassProperties mass;
  bool use_inertial = false;
  if (inertial) {
    check_attributes(inertial,
                     {"pos", "quat", "axisangle", "euler", "mass", "diaginertia", "fullinertia"});
    if (!inertial->Attribute("pos")) fail(inertial, "attribute 'pos' is required");
    if (!inertial->Attribute("mass")) fail(inertial, "attribute 'mass' is required");
    use_inertial = compiler_.inertia_from_geom != InertiaFromGeom::True;
  }
  if (use_inertial) {
    mass.mass = number(inertial, "mass");
    mass.com = vec3(inertial, "pos");
    if (mass.mass < 0.0) fail_attribute(inertial, "mass", "must not be negative");
    Orientation frame;
    read_orientation(inertial, frame);
    if (inertial->Attribute("fullinertia")) {
      if (inertial->Attribute("diaginertia"))
        fail(inertial, "give diaginertia or fullinertia, not both");
      if (frame.kind != Orientation::Kind::None) {
        fail(inertial, "fullinertia already fixes the axes; remove the orientation");
      }
      const auto v = numbers(inertial, "fullinertia", 6, 6);  // Ixx Iyy Izz Ixy Ixz Iyz
      mass.inertia = {v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2]};
    } else if (inertial->Attribute("diaginertia")) {
      const Vec3d principal = vec3(inertial, "diaginertia");
      if (principal[0] < 0 || principal[1] < 0 || principal[2] < 0) {
        fail_attribute(inertial, "diaginertia", "must not be negative");
      }
      mass.inertia = rotate_principal_inertia(orientation_quat(inertial, frame), principal);
    }
  } else if (compiler_.inertia_from_geom != InertiaFromGeom::False) {
    try {
      mass = combine_mass_elements(geom_masses);
    } catch (const std::domain_error& error) {
      fail(e, error.what());
    }
  }
  model_.body_mass.push_back(mass.mass);
  model_.body_com.push_back(mass.com);
  model_.body_inertia.push_back(mass.inertia);

  for (const XMLElement* c : children) read_body(c, id, child_class);
}

void Reader::add_joint(const XMLElement* e, int body, const JointSpec& spec,
                       const std::string& name) {
  if (spec.type == JointType::Free) {
    if (model_.body_parent[body] != 0) {
      fail(e, "a free joint is only allowed on a body whose parent is the world");
    }
  }
  const bool body_has_joints = !model_.joint_body.empty() && model_.joint_body.back() == body;
  if (body_has_joints &&
      (spec.type == JointType::Free || model_.joint_type.back() == JointType::Free)) {
    fail(e, "a free joint must be the only joint of its body");
  }

  const double axis_norm = std::sqrt(spec.axis[0] * spec.axis[0] + spec.axis[1] * spec.axis[1] +
                                     spec.axis[2] * spec.axis[2]);
  if (axis_norm < 1e-10) fail(e, "joint axis has zero length");

  bool limited = false;
  switch (spec.limited) {
    case Limited::True:
      limited = true;
      break;
    case Limited::False:
      limited = false;
      break;
    case Limited::Auto:
      if (compiler_.autolimits) {
        limited = spec.range_defined;
      } else if (spec.range_defined) {
        fail(e,
             "joint has a range but no 'limited'; MuJoCo 2.2.2 needs limited=\"true\" or "
             "\"false\" here (or <compiler autolimits=\"true\"/>)");
      }
      break;
  }
  std::array<double, 2> range = spec.range;
  if (spec.type != JointType::Free && compiler_.angle_in_degrees) {
    range = {range[0] * kDegreesToRadians, range[1] * kDegreesToRadians};
  }
  if (spec.type == JointType::Free) {
    limited = false;  // as MuJoCo does: a free joint has nothing to limit
  } else if (limited && spec.type == JointType::Hinge && !(range[0] < range[1])) {
    fail(e, "range[0] must be smaller than range[1] for a limited joint");
  } else if (limited && spec.type == JointType::Ball && range[0] != 0.0) {
    fail(e, "a limited ball joint needs range[0] = 0 (range[1] is the largest rotation angle)");
  }

  model_.joint_name.push_back(name);
  model_.joint_type.push_back(spec.type);
  model_.joint_body.push_back(body);
  model_.joint_pos.push_back(spec.pos);
  model_.joint_axis.push_back(
      {spec.axis[0] / axis_norm, spec.axis[1] / axis_norm, spec.axis[2] / axis_norm});
  model_.joint_limited.push_back(limited);
  model_.joint_range.push_back(range);
  model_.joint_stiffness.push_back(spec.stiffness);
  model_.joint_user.push_back(spec.user);
  // PD gains and torque limit follow PHC's convention for the `user` numbers.
  const auto& user = spec.user;
  model_.joint_kp.push_back(user.size() > 0 ? user[0] : 0.0);
  model_.joint_kd.push_back(user.size() > 1 ? user[1] : 0.0);
  model_.joint_torque_limit.push_back(user.size() > 3 ? user[3] : 0.0);
  for (int k = 0; k < joint_dof_count(spec.type); ++k) {
    model_.dof_armature.push_back(spec.armature);
    model_.dof_damping.push_back(spec.damping);
  }
  joint_line_.push_back(e->GetLineNum());
}

MassElement Reader::add_geom(const XMLElement* e, int body, const GeomSpec& spec) {
  Vec3d size = spec.size;
  Vec3d pos = spec.pos;
  Quatd quat = orientation_quat(e, spec.orientation);
  if (spec.fromto) {
    if (spec.type != GeomType::Capsule && spec.type != GeomType::Box) {
      fail(e, "fromto needs a capsule or box geom");
    }
    const FromtoFrame frame = fromto_frame(*spec.fromto);
    pos = frame.pos;
    quat = frame.quat;
    if (spec.type == GeomType::Capsule) {
      size[1] = frame.half_length;
    } else {
      size[1] = size[0];  // a box along a segment has a square section, as in MuJoCo
      size[2] = frame.half_length;
    }
  }
  switch (spec.type) {
    case GeomType::Plane:
      if (body != 0) fail(e, "plane geoms are only supported on the world body");
      if (size[0] < 0 || size[1] < 0 || size[2] < 0) fail(e, "plane sizes must not be negative");
      break;
    case GeomType::Sphere:
      if (!(size[0] > 0)) fail(e, "a sphere needs a positive radius (size)");
      break;
    case GeomType::Capsule:
      if (!(size[0] > 0) || !(size[1] > 0)) {
        fail(e,
             "a capsule needs a positive radius and half length (size=\"r h\" or size=\"r\" "
             "with fromto)");
      }
      break;
    case GeomType::Box:
      if (!(size[0] > 0) || !(size[1] > 0) || !(size[2] > 0)) {
        fail(e, "a box needs three positive half sizes");
      }
      break;
  }
  if (spec.density < 0.0 || (spec.mass && *spec.mass < 0.0)) {
    fail(e, "mass and density must not be negative");
  }
  // An explicit mass wins over density, as in MuJoCo.
  const double mass = spec.mass ? *spec.mass : spec.density * geom_volume(spec.type, size);

  model_.geom_name.push_back(e->Attribute("name") ? e->Attribute("name") : "");
  model_.geom_type.push_back(spec.type);
  model_.geom_body.push_back(body);
  model_.geom_pos.push_back(pos);
  model_.geom_quat.push_back(quat);
  model_.geom_size.push_back(size);
  model_.geom_friction.push_back(spec.friction);
  model_.geom_contype.push_back(spec.contype);
  model_.geom_conaffinity.push_back(spec.conaffinity);
  model_.geom_condim.push_back(spec.condim);
  model_.geom_margin.push_back(spec.margin);
  model_.geom_mass.push_back(mass);
  model_.geom_rgba.push_back(spec.rgba);
  geom_line_.push_back(e->GetLineNum());
  return MassElement{mass, pos, quat, geom_principal_inertia(spec.type, size, mass)};
}

void Reader::read_contact(const XMLElement* e) {
  check_attributes(e, {});
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string_view(c->Name()) != "exclude") {
      fail(c, "unsupported element in <contact> (supported: exclude)");
    }
    check_attributes(c, {"name", "body1", "body2"});
    std::array<int, 2> ids{};
    for (int k = 0; k < 2; ++k) {
      const char* attribute = k == 0 ? "body1" : "body2";
      const char* body = c->Attribute(attribute);
      if (!body) fail(c, std::string("attribute '") + attribute + "' is required");
      ids[k] = model_.find_body(body);
      if (ids[k] < 0) fail_attribute(c, attribute, std::string("unknown body \"") + body + "\"");
    }
    model_.contact_exclude.emplace_back(std::min(ids[0], ids[1]), std::max(ids[0], ids[1]));
  }
}

void Reader::read_actuator(const XMLElement* e) {
  check_attributes(e, {});
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string_view(c->Name()) != "motor") {
      fail(c, "unsupported actuator (supported: motor)");
    }
    MotorSpec spec = class_for(c, "main").motor;
    apply_motor_attributes(c, spec);
    const char* joint = c->Attribute("joint");
    if (!joint) fail(c, "attribute 'joint' is required (motors drive joints)");
    const int j = model_.find_joint(joint);
    if (j < 0) fail_attribute(c, "joint", std::string("unknown joint \"") + joint + "\"");
    if (model_.joint_type[j] != JointType::Hinge) {
      fail_attribute(c, "joint", "motors are only supported on hinge joints");
    }
    model_.actuator_name.push_back(c->Attribute("name") ? c->Attribute("name") : "");
    model_.actuator_joint.push_back(j);
    model_.actuator_gear.push_back(spec.gear);
    actuator_line_.push_back(c->GetLineNum());
  }
}

void Reader::read_sensor(const XMLElement* e) {
  check_attributes(e, {});
  if (e->FirstChildElement()) fail(e->FirstChildElement(), "sensors are not supported");
}

void Reader::check_unique_names(const std::vector<std::string>& names,
                                const std::vector<int>& lines, const char* what) const {
  std::map<std::string, int> first_line;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) continue;
    const auto [it, inserted] = first_line.emplace(names[i], lines[i]);
    if (!inserted) {
      const std::string first = it->second > 0
                                    ? "first defined on line " + std::to_string(it->second)
                                    : "the name of the world body";
      throw MjcfError(file_, lines[i],
                      std::string("<") + what + " name=\"" + names[i] + "\">: duplicate " + what +
                          " name (" + first + ")");
    }
  }
}

void Reader::check_moving_bodies_have_mass() const {
  // MuJoCo refuses a body that moves but has no mass or inertia, unless a child welded to it
  // (a child without joints) carries mass for it.
  const Model& m = model_;
  for (int b = 1; b < m.nbody(); ++b) {
    if (m.body_dof_count[b] == 0) continue;
    const Vec3d& principal = m.body_principal_inertia[b];
    const bool has_mass = m.body_mass[b] >= kMinMassOrInertia && principal[2] >= kMinMassOrInertia;
    if (has_mass) continue;
    bool welded_child_has_mass = false;
    for (int c = b + 1; c < m.nbody(); ++c) {
      if (m.body_parent[c] == b && m.body_dof_count[c] == 0 &&
          m.body_mass[c] >= kMinMassOrInertia) {
        welded_child_has_mass = true;
      }
    }
    if (!welded_child_has_mass) {
      throw MjcfError(file_, body_line_[b],
                      "<body name=\"" + m.body_name[b] +
                          "\">: a body with joints needs positive mass and inertia (add a geom "
                          "with volume, or an <inertial>)");
    }
  }
}

}  // namespace

MjcfError::MjcfError(const std::string& file_name, int line_number, const std::string& problem)
    : std::runtime_error(format_message(file_name, line_number, problem)),
      file(file_name),
      line(line_number) {}

Model load_mjcf_string(const std::string& xml, const std::string& name_for_messages) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw MjcfError(name_for_messages, doc.ErrorLineNum(),
                    std::string("malformed XML: ") + doc.ErrorStr());
  }
  return Reader(name_for_messages).read(doc);
}

Model load_mjcf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MjcfError(path, 0, std::string("cannot open the file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw MjcfError(path, 0, "error while reading the file");
  return load_mjcf_string(text.str(), path);
}

}  // namespace mpyr::engine
