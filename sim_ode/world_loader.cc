#include "sim_ode/world_loader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "idl/validation/bounded_file.h"
#include "idl/validation/checked_number.h"
#include "sim_ode/start_pose_check.h"

namespace pmesh::sim {
namespace {

using validation::Range;

constexpr double kDegToRad = std::numbers::pi / 180.0;

// What each kind of number may be (the ranges in sim_ode/README.md). A world is an indoor
// scene: ten kilometres either way and a kilometre of obstacle are already far beyond it.
constexpr Range kCoordinate = Range::closed(-1e4, 1e4, "m");
constexpr Range kSize = Range::above(0, 1e3, "m");
constexpr Range kAngle = Range::closed(-3600, 3600, "degrees");
constexpr Range kGravity = Range::closed(-100, 100, "m/s^2");
constexpr Range kFriction = Range::above(0, 100);

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

// Reads one YAML mapping, remembering where it is so errors can name file, line and field.
class Reader {
 public:
  Reader(const std::string& file, YAML::Node node, std::string field)
      : file_(file), node_(std::move(node)), field_(std::move(field)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& sub,
                         const std::string& what) const {
    const int line = at.IsDefined() ? line_of(at) : line_of(node_);
    throw WorldFileError(file_, line, join(sub), what);
  }

  void require_map() const {
    if (!node_.IsMap()) fail(node_, "", "expected a mapping");
  }

  // Rejects keys the format does not know, so that a typo is an error, not a silent default.
  void only_keys(std::initializer_list<const char*> allowed) const {
    require_map();
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      bool known = false;
      for (const char* a : allowed)
        known = known || key == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed)
          list += std::string(list.empty() ? "" : ", ") + a;
        fail(kv.first, key, "unknown field (expected one of: " + list + ")");
      }
    }
  }

  bool has(const char* key) const { return node_[key].IsDefined() && !node_[key].IsNull(); }

  double number(const char* key, const Range& range,
                std::optional<double> fallback = std::nullopt) const {
    const YAML::Node n = node_[key];
    if (!n.IsDefined() || n.IsNull()) {
      if (fallback) return *fallback;
      fail(node_, key, "missing required field");
    }
    return as_number(n, key, range);
  }

  std::string text(const char* key, const std::string& fallback) const {
    const YAML::Node n = node_[key];
    if (!n.IsDefined() || n.IsNull()) return fallback;
    if (!n.IsScalar()) fail(n, key, "expected a string");
    return n.as<std::string>();
  }

  std::vector<double> numbers(const char* key, size_t count, const std::string& shape,
                              const Range& range) const {
    const YAML::Node n = node_[key];
    if (!n.IsDefined() || n.IsNull()) fail(node_, key, "missing required field " + shape);
    if (!n.IsSequence() || n.size() != count) {
      fail(n, key, "expected " + std::to_string(count) + " numbers " + shape);
    }
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i)
      out.push_back(as_number(n[i], std::string(key) + "[" + std::to_string(i) + "]", range));
    return out;
  }

  Reader child(const char* key) const { return Reader(file_, node_[key], join(key)); }
  const YAML::Node& node() const { return node_; }
  const std::string& field() const { return field_; }
  const std::string& file() const { return file_; }

 private:
  std::string join(const std::string& sub) const {
    if (sub.empty()) return field_;
    return field_.empty() ? sub : field_ + "." + sub;
  }

  double as_number(const YAML::Node& n, const std::string& sub, const Range& range) const {
    if (!n.IsScalar()) fail(n, sub, "expected a number");
    double v = 0;
    if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      fail(n, sub,
           "expected a finite number within " + range.describe() + ", got '" +
               n.Scalar().substr(0, 40) + "'");
    }
    const std::string why = validation::range_error(v, range);
    if (!why.empty()) fail(n, sub, why);
    return v;
  }

  const std::string& file_;
  YAML::Node node_;
  std::string field_;
};

// Iterates a top-level list (walls, boxes, cylinders), giving each element a Reader.
template <typename Fn>
void each_item(const Reader& root, const char* key, Fn&& fn) {
  const YAML::Node list = root.node()[key];
  if (!list.IsDefined() || list.IsNull()) return;
  if (!list.IsSequence()) root.fail(list, key, "expected a list");
  for (size_t i = 0; i < list.size(); ++i) {
    Reader item(root.file(), list[i], std::string(key) + "[" + std::to_string(i) + "]");
    item.require_map();
    fn(item, i);
  }
}

void check_unique_name(const Reader& item, const std::string& name, std::set<std::string>& names) {
  if (!names.insert(name).second)
    item.fail(item.node()["name"], "name", "duplicate obstacle name '" + name + "'");
}

// The optional `camera:` section (sim_ode/README.md): every field optional, defaults in
// StereoRigSpec, every number checked against its range like the rest of the file.
void parse_camera(const Reader& cam, StereoRigSpec& rig) {
  cam.only_keys({"width", "height", "hfov_deg", "baseline", "mount", "distortion",
                 "right_misalignment", "noise", "rate_hz", "front_region"});
  constexpr Range kPixels = Range::closed(16, 4096, "pixels");
  auto whole = [&](const char* key, int fallback) {
    const double v = cam.number(key, kPixels, fallback);
    if (v != std::floor(v))
      cam.fail(cam.node()[key], key, "expected a whole number of pixels from 16 to 4096");
    return static_cast<int>(v);
  };
  rig.width = whole("width", rig.width);
  rig.height = whole("height", rig.height);
  rig.hfov =
      cam.number("hfov_deg", Range::closed(5, 150, "degrees"), rig.hfov / kDegToRad) * kDegToRad;
  rig.baseline = cam.number("baseline", Range::above(0, 2, "m"), rig.baseline);
  if (cam.has("mount")) {
    Reader mount = cam.child("mount");
    mount.only_keys({"forward", "lateral", "height", "pitch_deg"});
    rig.forward = mount.number("forward", Range::closed(-2, 2, "m"), rig.forward);
    rig.lateral = mount.number("lateral", Range::closed(-2, 2, "m"), rig.lateral);
    rig.height_above_floor =
        mount.number("height", Range::above(0, 5, "m"), rig.height_above_floor);
    rig.pitch =
        mount.number("pitch_deg", Range::closed(-60, 60, "degrees"), rig.pitch / kDegToRad) *
        kDegToRad;
  }
  if (cam.has("distortion")) {
    const auto d = cam.numbers("distortion", 4, "[k1, k2, p1, p2]", Range::closed(-1, 1));
    for (int i = 0; i < 4; ++i)
      rig.distortion[i] = d[i];
  }
  if (cam.has("right_misalignment")) {
    Reader mis = cam.child("right_misalignment");
    mis.only_keys({"yaw_deg", "pitch_deg", "roll_deg", "offset"});
    constexpr Range kSmallAngle = Range::closed(-5, 5, "degrees");
    rig.right_yaw = mis.number("yaw_deg", kSmallAngle, rig.right_yaw / kDegToRad) * kDegToRad;
    rig.right_pitch = mis.number("pitch_deg", kSmallAngle, rig.right_pitch / kDegToRad) * kDegToRad;
    rig.right_roll = mis.number("roll_deg", kSmallAngle, rig.right_roll / kDegToRad) * kDegToRad;
    if (mis.has("offset")) {
      const auto o = mis.numbers("offset", 3, "[x, y, z] in metres (left camera frame)",
                                 Range::closed(-0.05, 0.05, "m"));
      for (int i = 0; i < 3; ++i)
        rig.right_offset[i] = o[i];
    }
  }
  rig.noise_stddev = cam.number("noise", Range::closed(0, 50, "grey levels"), rig.noise_stddev);
  rig.rate_hz = cam.number("rate_hz", Range::above(0, 100, "Hz"), rig.rate_hz);
  if (cam.has("front_region")) {
    Reader region = cam.child("front_region");
    region.only_keys({"min_forward", "max_range", "half_width"});
    rig.front_min_forward =
        region.number("min_forward", Range::closed(-5, 50, "m"), rig.front_min_forward);
    rig.front_max_range = region.number("max_range", Range::above(0, 50, "m"), rig.front_max_range);
    rig.front_half_width =
        region.number("half_width", Range::above(0, 10, "m"), rig.front_half_width);
    if (!(rig.front_min_forward < rig.front_max_range))
      region.fail(region.node()["min_forward"], "min_forward", "must be less than max_range");
  }
}

WorldSpec parse_root(const YAML::Node& doc, const std::string& file) {
  Reader root(file, doc, "");
  if (!doc.IsMap())
    throw WorldFileError(file, line_of(doc), "(document)", "expected a mapping at the top level");
  root.only_keys({"name", "gravity", "floor", "start", "walls", "boxes", "cylinders", "camera",
                  "goal", "movers", "doors", "generated"});

  WorldSpec spec;
  spec.source = file;
  spec.name = root.text("name", "world");
  if (root.has("gravity")) {
    const auto g = root.numbers("gravity", 3, "[x, y, z] in m/s^2", kGravity);
    for (int i = 0; i < 3; ++i)
      spec.gravity[i] = g[i];
  }
  if (root.has("floor")) {
    Reader floor = root.child("floor");
    floor.only_keys({"friction"});
    spec.floor_friction = floor.number("friction", kFriction, 1.0);
  }
  if (root.has("start")) {
    Reader start = root.child("start");
    start.only_keys({"x", "y", "theta_deg"});
    spec.start.x = start.number("x", kCoordinate);
    spec.start.y = start.number("y", kCoordinate);
    spec.start.theta = start.number("theta_deg", kAngle, 0.0) * kDegToRad;
  }

  if (root.has("camera")) parse_camera(root.child("camera"), spec.camera);
  if (root.has("goal")) {
    Reader goal = root.child("goal");
    goal.only_keys({"x", "y"});
    spec.goal = Point2D{goal.number("x", kCoordinate), goal.number("y", kCoordinate)};
  }
  if (root.has("generated")) {
    Reader gen = root.child("generated");
    gen.only_keys({"kind", "seed"});
    spec.kind = gen.text("kind", "");
    spec.seed = static_cast<uint64_t>(gen.number("seed", Range::closed(0, 9.007e15), 0.0));
  }

  std::set<std::string> names;
  each_item(root, "walls", [&](const Reader& item, size_t i) {
    item.only_keys({"name", "from", "to", "thickness", "height"});
    const auto a = item.numbers("from", 2, "[x, y] in metres", kCoordinate);
    const auto b = item.numbers("to", 2, "[x, y] in metres", kCoordinate);
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    if (length <= 0)
      item.fail(item.node()["to"], "to", "a wall needs 'from' and 'to' at different points");
    BoxSpec box;
    box.name = item.text("name", "wall" + std::to_string(i));
    box.is_wall = true;
    box.x = (a[0] + b[0]) / 2;
    box.y = (a[1] + b[1]) / 2;
    box.size_x = length;
    box.size_y = item.number("thickness", kSize, 0.1);
    box.height = item.number("height", kSize, 0.6);
    box.yaw = std::atan2(b[1] - a[1], b[0] - a[0]);
    check_unique_name(item, box.name, names);
    spec.boxes.push_back(box);
  });
  each_item(root, "boxes", [&](const Reader& item, size_t i) {
    item.only_keys({"name", "center", "size", "yaw_deg"});
    const auto c = item.numbers("center", 2, "[x, y] in metres", kCoordinate);
    const auto s = item.numbers("size", 3, "[x, y, height] in metres", kSize);
    BoxSpec box;
    box.name = item.text("name", "box" + std::to_string(i));
    box.x = c[0];
    box.y = c[1];
    box.size_x = s[0];
    box.size_y = s[1];
    box.height = s[2];
    box.yaw = item.number("yaw_deg", kAngle, 0.0) * kDegToRad;
    check_unique_name(item, box.name, names);
    spec.boxes.push_back(box);
  });
  each_item(root, "cylinders", [&](const Reader& item, size_t i) {
    item.only_keys({"name", "center", "radius", "height"});
    const auto c = item.numbers("center", 2, "[x, y] in metres", kCoordinate);
    CylinderSpec cyl;
    cyl.name = item.text("name", "cylinder" + std::to_string(i));
    cyl.x = c[0];
    cyl.y = c[1];
    cyl.radius = item.number("radius", kSize);
    cyl.height = item.number("height", kSize, 0.6);
    check_unique_name(item, cyl.name, names);
    spec.cylinders.push_back(cyl);
  });
  each_item(root, "movers", [&](const Reader& item, size_t i) {
    item.only_keys(
        {"name", "size", "radius", "height", "yaw_deg", "path", "speed", "loop", "start_delay"});
    MoverSpec m;
    m.name = item.text("name", "mover" + std::to_string(i));
    if (item.has("radius") == item.has("size"))
      item.fail(item.node(), "", "a mover needs either 'size: [x, y]' or 'radius'");
    if (item.has("size")) {
      const auto s = item.numbers("size", 2, "[x, y] in metres", kSize);
      m.size_x = s[0];
      m.size_y = s[1];
    } else {
      m.radius = item.number("radius", kSize);
    }
    m.height = item.number("height", kSize, 1.7);
    m.yaw = item.number("yaw_deg", kAngle, 0.0) * kDegToRad;
    m.speed = item.number("speed", Range::closed(0, 5, "m/s"), 0.5);
    m.start_delay_s = item.number("start_delay", Range::closed(0, 1e6, "s"), 0.0);
    const std::string loop = item.text("loop", "false");
    if (loop != "true" && loop != "false")
      item.fail(item.node()["loop"], "loop", "expected true or false, got '" + loop + "'");
    m.loop = loop == "true";
    const YAML::Node path = item.node()["path"];
    if (!path.IsDefined() || !path.IsSequence() || path.size() < 2)
      item.fail(path, "path", "expected a list of at least two [x, y] points");
    for (size_t k = 0; k < path.size(); ++k) {
      const std::string field = item.field() + ".path[" + std::to_string(k) + "]";
      const YAML::Node pt = path[k];
      if (!pt.IsSequence() || pt.size() != 2)
        throw WorldFileError(item.file(), line_of(pt), field, "expected [x, y] in metres");
      Point2D p;
      for (int c = 0; c < 2; ++c) {
        double v = 0;
        if (!pt[c].IsScalar() || !YAML::convert<double>::decode(pt[c], v) || !std::isfinite(v) ||
            !validation::range_error(v, kCoordinate).empty())
          throw WorldFileError(item.file(), line_of(pt), field,
                               "expected a finite number within " + kCoordinate.describe());
        (c == 0 ? p.x : p.y) = v;
      }
      m.path.push_back(p);
    }
    check_unique_name(item, m.name, names);
    spec.movers.push_back(m);
  });
  each_item(root, "doors", [&](const Reader& item, size_t i) {
    item.only_keys({"name", "from", "to"});
    const auto a = item.numbers("from", 2, "[x, y] in metres", kCoordinate);
    const auto b = item.numbers("to", 2, "[x, y] in metres", kCoordinate);
    spec.doors.push_back(
        {item.text("name", "door" + std::to_string(i)), {a[0], a[1]}, {b[0], b[1]}});
  });
  const std::string problem = start_pose_problem(spec, spec.start);
  if (!problem.empty()) {
    if (root.has("start")) root.fail(doc["start"], "start", problem);
    throw WorldFileError(file, 0, "start", problem + " (the default start, (0, 0) facing +x)");
  }
  return spec;
}

}  // namespace

WorldFileError::WorldFileError(std::string file, int line, std::string field,
                               const std::string& what)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " +
                         (field.empty() ? "" : field + ": ") + what),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)) {}

WorldSpec parse_world(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw WorldFileError(source_name, e.mark.is_null() ? 0 : e.mark.line + 1, "(syntax)", e.msg);
  }
  try {
    return parse_root(doc, source_name);
  } catch (const WorldFileError&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw WorldFileError(source_name, e.mark.is_null() ? 0 : e.mark.line + 1, "(document)", e.msg);
  }
}

WorldSpec load_world_file(const std::string& path, std::size_t max_bytes) {
  std::string text;
  try {
    text = validation::read_bounded_file(path, max_bytes, "world file");
  } catch (const validation::FileLimitError& e) {
    throw WorldFileError(path, 0, "", e.what());
  }
  return parse_world(text, path);
}

}  // namespace pmesh::sim
