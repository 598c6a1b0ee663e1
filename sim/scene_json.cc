#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <core/format.h>
#include <sim/scene_check.h>
#include <sim/scene_json.h>

namespace gf::sim {
namespace {

using nlohmann::json;

// Deeper nesting than this cannot be a scene; refusing it bounds the parser's work.
constexpr int kMaxDepth = 16;

std::string TypeName(const json& value) {
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_boolean()) return "a boolean";
  if (value.is_null()) return "null";
  if (value.is_array()) return "an array";
  return "an object";
}

std::string Quoted(const std::string& s) {
  return json(s).dump(-1, ' ', true, json::error_handler_t::replace);
}

struct DepthExceeded {};
struct DuplicateKey {
  std::string path;
  std::string key;
};

// Tracks the JSON path of every parse event so that duplicate keys can be reported where they are.
class PathTracker {
 public:
  // The path of the containing object or array.
  std::string Path() const {
    std::string path;
    for (const Frame& frame : frames_) path += frame.segment;
    return path.empty() ? "$" : path;
  }

  // Where the parser is now: the field whose key was read last, or the next array slot.
  std::string CurrentPath() const {
    if (frames_.empty()) return "$";
    const Frame& frame = frames_.back();
    if (frame.is_array) return Path() + "[" + std::to_string(frame.count) + "]";
    return frame.key.empty() ? Path() : Path() + "." + frame.key;
  }

  bool operator()(int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (depth >= kMaxDepth) throw DepthExceeded{};
        frames_.push_back({event == json::parse_event_t::array_start, ElementSegment(), {}, {}, 0});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& frame = frames_.back();
        frame.key = parsed.get<std::string>();
        if (!frame.keys.insert(frame.key).second) throw DuplicateKey{Path(), frame.key};
        break;
      }
      case json::parse_event_t::value:
        ElementSegment();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool is_array;
    std::string segment;
    std::set<std::string> keys;
    std::string key;
    size_t count;
  };

  // The path segment of the element that starts now, consuming an array slot.
  std::string ElementSegment() {
    if (frames_.empty()) return "$";
    Frame& parent = frames_.back();
    if (parent.is_array) return "[" + std::to_string(parent.count++) + "]";
    return "." + parent.key;
  }

  std::vector<Frame> frames_;
};

std::string LineColumn(std::string_view text, size_t byte) {
  size_t line = 1;
  size_t column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// nlohmann's messages start with "[json.exception.parse_error.101] parse error at line 1,
// column 2: "; keep only what follows, since we print the position ourselves.
std::string ParseErrorReason(const std::string& what) {
  std::string reason = what;
  if (reason.starts_with("[json.exception.")) {
    const size_t end = reason.find("] ");
    if (end != std::string::npos) reason = reason.substr(end + 2);
  }
  const std::string marker = ": ";
  if (reason.starts_with("parse error")) {
    const size_t pos = reason.find(marker);
    if (pos != std::string::npos) reason = reason.substr(pos + marker.size());
  }
  return reason;
}

enum class Sign { kAny, kPositive };

// Reads the fields of one JSON object, recording a problem for each field that is wrong.
class FieldReader {
 public:
  FieldReader(const json& object, std::string path, SceneProblems& problems)
      : object_(object), path_(std::move(path)), problems_(problems), start_(problems.size()) {}

  bool failed() const { return problems_.size() > start_; }
  bool Has(const char* key) const { return object_.contains(key); }
  std::string PathOf(const std::string& key) const { return path_ + "." + key; }

  void Problem(const std::string& key, std::string message) {
    problems_.push_back({key.empty() ? path_ : PathOf(key), std::move(message)});
  }

  const json* Field(const char* key, const char* expected) {
    auto it = object_.find(key);
    if (it == object_.end()) {
      Problem(key, std::string("missing; expected ") + expected);
      return nullptr;
    }
    return &*it;
  }

  double Number(const char* key, Sign sign, const char* unit) {
    const std::string expected =
        std::string(sign == Sign::kPositive ? "a positive number" : "a number") + " (" + unit + ")";
    const json* value = Field(key, expected.c_str());
    if (value == nullptr) return 0.0;
    if (!value->is_number()) {
      Problem(key, "expected " + expected + ", got " + TypeName(*value));
      return 0.0;
    }
    const double v = value->get<double>();
    if (!std::isfinite(v)) {
      Problem(key, "expected a finite number (" + std::string(unit) + "), got " + value->dump());
      return 0.0;
    }
    if (sign == Sign::kPositive && v <= 0.0) {
      Problem(key, "must be positive (" + std::string(unit) + "), got " + core::FormatNumber(v));
      return 0.0;
    }
    return v;
  }

  std::string String(const char* key, const char* expected) {
    const json* value = Field(key, expected);
    if (value == nullptr) return {};
    if (!value->is_string()) {
      Problem(key, std::string("expected ") + expected + ", got " + TypeName(*value));
      return {};
    }
    return value->get<std::string>();
  }

  bool Bool(const char* key) {
    const json* value = Field(key, "true or false");
    if (value == nullptr) return false;
    if (!value->is_boolean()) {
      Problem(key, "expected true or false, got " + TypeName(*value));
      return false;
    }
    return value->get<bool>();
  }

  // Flags every key not in `allowed`; `hint` is added to the message (e.g. why it is not used).
  void RejectUnknown(std::initializer_list<const char*> allowed, const std::string& hint) {
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      bool known = false;
      for (const char* key : allowed) known = known || it.key() == key;
      if (known) continue;
      Problem(it.key(),
              fmt::format("unknown field{}; expected one of {}", hint, fmt::join(allowed, ", ")));
    }
  }

 private:
  const json& object_;
  std::string path_;
  SceneProblems& problems_;
  size_t start_;
};

core::Shelf ReadShelf(const json& value, SceneProblems& problems) {
  FieldReader r(value, "$.shelf", problems);
  core::Shelf shelf;
  shelf.x_min = r.Number("x_min", Sign::kAny, "metres");
  shelf.x_max = r.Number("x_max", Sign::kAny, "metres");
  shelf.y_min = r.Number("y_min", Sign::kAny, "metres");
  shelf.y_max = r.Number("y_max", Sign::kAny, "metres");
  shelf.wall_height = r.Number("wall_height", Sign::kPositive, "metres");
  shelf.wall_thickness = r.Number("wall_thickness", Sign::kPositive, "metres");
  shelf.surface_z = r.Number("surface_z", Sign::kAny, "metres");
  constexpr const char* kSides = "one of \"x_min\", \"x_max\", \"y_min\", \"y_max\"";
  const std::string side = r.String("open_side", kSides);
  if (r.Has("open_side") && value["open_side"].is_string()) {
    if (auto parsed = core::ParseSide(side)) {
      shelf.open_side = *parsed;
    } else {
      r.Problem("open_side", std::string("expected ") + kSides + ", got " + Quoted(side));
    }
  }
  r.RejectUnknown({"x_min", "x_max", "y_min", "y_max", "wall_height", "wall_thickness", "open_side",
                   "surface_z"},
                  "");
  return shelf;
}

// The robot's start pose and, when given, its hand (core::kHandNames; the prototype's otherwise).
void ReadRobot(const json& value, core::Scene& scene, SceneProblems& problems) {
  FieldReader r(value, "$.robot", problems);
  scene.robot.x = r.Number("x", Sign::kAny, "metres");
  scene.robot.y = r.Number("y", Sign::kAny, "metres");
  scene.robot.yaw = r.Number("yaw", Sign::kAny, "radians");
  if (r.Has("hand")) {
    const std::string expected = "one of " + core::kHandNames.List();
    const std::string hand = r.String("hand", expected.c_str());
    if (value["hand"].is_string()) {
      if (auto parsed = core::kHandNames.Parse(hand)) {
        scene.hand = *parsed;
      } else {
        r.Problem("hand", "expected " + expected + ", got " + Quoted(hand));
      }
    }
  }
  r.RejectUnknown({"x", "y", "yaw", "hand"}, "");
}

core::SceneObject ReadObject(const json& value, const std::string& path, SceneProblems& problems) {
  core::SceneObject object;
  FieldReader r(value, path, problems);
  object.name = r.String("name", "a non-empty string");
  if (r.Has("name") && value["name"].is_string() && object.name.empty()) {
    r.Problem("name", "must not be empty");
  }
  constexpr const char* kShapes = "\"cylinder\" or \"box\"";
  const std::string shape = r.String("shape", kShapes);
  bool known_shape = true;
  if (shape == "cylinder") {
    object.shape = core::ObjectShape::kCylinder;
    object.radius = r.Number("radius", Sign::kPositive, "metres");
  } else if (shape == "box") {
    object.shape = core::ObjectShape::kBox;
    object.size_x = r.Number("size_x", Sign::kPositive, "metres, full extent");
    object.size_y = r.Number("size_y", Sign::kPositive, "metres, full extent");
  } else {
    known_shape = false;
    if (r.Has("shape") && value["shape"].is_string()) {
      r.Problem("shape", std::string("expected ") + kShapes + ", got " + Quoted(shape));
    }
  }
  object.height = r.Number("height", Sign::kPositive, "metres");
  object.mass = r.Number("mass", Sign::kPositive, "kilograms");
  object.pose.x = r.Number("x", Sign::kAny, "metres");
  object.pose.y = r.Number("y", Sign::kAny, "metres");
  object.pose.yaw = r.Number("yaw", Sign::kAny, "radians");
  object.goal = r.Bool("goal");
  if (r.Has("friction"))
    object.friction = r.Number("friction", Sign::kPositive, "sliding friction coefficient");
  if (!known_shape) {
    r.RejectUnknown({"name", "shape", "radius", "size_x", "size_y", "height", "mass", "x", "y",
                     "yaw", "goal", "friction"},
                    "");
  } else if (object.shape == core::ObjectShape::kCylinder) {
    r.RejectUnknown(
        {"name", "shape", "radius", "height", "mass", "x", "y", "yaw", "goal", "friction"},
        " for a cylinder (boxes take size_x and size_y)");
  } else {
    r.RejectUnknown({"name", "shape", "size_x", "size_y", "height", "mass", "x", "y", "yaw", "goal",
                     "friction"},
                    " for a box (cylinders take radius)");
  }
  return object;
}

void ReadDocument(const json& doc, core::Scene& scene, SceneProblems& problems) {
  if (!doc.is_object()) {
    problems.push_back(
        {"$", "expected a JSON object with name, shelf, robot and objects, got " + TypeName(doc)});
    return;
  }
  FieldReader r(doc, "$", problems);
  scene.name = r.String("name", "a string naming the scene");
  if (r.Has("source")) scene.source = r.String("source", "a string");
  if (const json* shelf = r.Field("shelf", "an object with the shelf's dimensions")) {
    if (shelf->is_object()) {
      scene.shelf = ReadShelf(*shelf, problems);
    } else {
      r.Problem("shelf", "expected an object with the shelf's dimensions, got " + TypeName(*shelf));
    }
  }
  if (const json* robot = r.Field("robot", "an object {x, y, yaw, hand}")) {
    if (robot->is_object()) {
      ReadRobot(*robot, scene, problems);
    } else {
      r.Problem("robot", "expected an object {x, y, yaw, hand}, got " + TypeName(*robot));
    }
  }
  if (const json* objects = r.Field("objects", "a list of objects")) {
    if (!objects->is_array()) {
      r.Problem("objects", "expected a list of objects, got " + TypeName(*objects));
    } else {
      for (size_t i = 0; i < objects->size(); ++i) {
        const std::string path = "$.objects[" + std::to_string(i) + "]";
        const json& item = (*objects)[i];
        if (!item.is_object()) {
          problems.push_back({path, "expected an object, got " + TypeName(item)});
          continue;
        }
        scene.objects.push_back(ReadObject(item, path, problems));
      }
    }
  }
  r.RejectUnknown({"name", "source", "shelf", "robot", "objects"}, "");
}

}  // namespace

std::string FormatProblems(const SceneProblems& problems, const std::string& prefix) {
  std::string out;
  for (const SceneProblem& p : problems) {
    if (!out.empty()) out += '\n';
    if (!prefix.empty()) out += prefix + ": ";
    out += p.path + ": " + p.message;
  }
  return out;
}

SceneParse ParseSceneJson(std::string_view text) {
  SceneParse result;
  json doc;
  PathTracker tracker;
  try {
    doc = json::parse(
        text.begin(), text.end(),
        [&tracker](int depth, json::parse_event_t event, json& parsed) {
          return tracker(depth, event, parsed);
        },
        /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    result.problems.push_back({tracker.CurrentPath(),
                               "invalid JSON at " + LineColumn(text, e.byte == 0 ? 0 : e.byte - 1) +
                                   ": " + ParseErrorReason(e.what())});
    return result;
  } catch (const json::out_of_range& e) {
    // The only range error of parsing: a number beyond double's range, such as 1e999.
    result.problems.push_back(
        {tracker.CurrentPath(),
         "expected a finite number, got one out of range (" + ParseErrorReason(e.what()) + ")"});
    return result;
  } catch (const DepthExceeded&) {
    result.problems.push_back({"$", "nested deeper than " + std::to_string(kMaxDepth) +
                                        " levels; a scene is at most 4 levels deep"});
    return result;
  } catch (const DuplicateKey& e) {
    result.problems.push_back(
        {e.path + "." + e.key, "duplicate key " + Quoted(e.key) + "; every field may appear once"});
    return result;
  } catch (const json::exception& e) {
    result.problems.push_back(
        {tracker.CurrentPath(), std::string("invalid JSON: ") + ParseErrorReason(e.what())});
    return result;
  }
  core::Scene scene;
  ReadDocument(doc, scene, result.problems);
  if (!result.problems.empty()) return result;
  result.problems = CheckScene(scene);
  if (result.problems.empty()) result.scene = std::move(scene);
  return result;
}

SceneParse ReadSceneFile(const std::filesystem::path& path) {
  SceneParse result;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    result.problems.push_back({"$", "cannot read: no such file"});
    return result;
  }
  if (!std::filesystem::is_regular_file(status)) {
    result.problems.push_back({"$", "cannot read: not a regular file"});
    return result;
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) {
    result.problems.push_back({"$", "cannot read: " + ec.message()});
    return result;
  }
  if (size > kMaxSceneFileBytes) {
    result.problems.push_back({"$", "file is " + std::to_string(size) +
                                        " bytes; scene files are small JSON documents (at most " +
                                        std::to_string(kMaxSceneFileBytes) + " bytes)"});
    return result;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) {
    result.problems.push_back({"$", "cannot read: I/O error"});
    return result;
  }
  return ParseSceneJson(text.str());
}

core::Result<core::Scene> LoadScene(const std::filesystem::path& path) {
  SceneParse parse = ReadSceneFile(path);
  if (!parse.scene) return core::Status::Error(FormatProblems(parse.problems, path.string()));
  return std::move(*parse.scene);
}

std::string WriteSceneJson(const core::Scene& scene) {
  using ordered = nlohmann::ordered_json;
  ordered doc;
  doc["name"] = scene.name;
  if (!scene.source.empty()) doc["source"] = scene.source;
  const core::Shelf& s = scene.shelf;
  doc["shelf"] = ordered{{"x_min", s.x_min},
                         {"x_max", s.x_max},
                         {"y_min", s.y_min},
                         {"y_max", s.y_max},
                         {"wall_height", s.wall_height},
                         {"wall_thickness", s.wall_thickness},
                         {"open_side", std::string(core::SideName(s.open_side))},
                         {"surface_z", s.surface_z}};
  doc["robot"] = ordered{{"x", scene.robot.x},
                         {"y", scene.robot.y},
                         {"yaw", scene.robot.yaw},
                         {"hand", std::string(core::kHandNames.Name(scene.hand))}};
  ordered objects = ordered::array();
  for (const core::SceneObject& o : scene.objects) {
    ordered item;
    item["name"] = o.name;
    if (o.shape == core::ObjectShape::kCylinder) {
      item["shape"] = "cylinder";
      item["radius"] = o.radius;
    } else {
      item["shape"] = "box";
      item["size_x"] = o.size_x;
      item["size_y"] = o.size_y;
    }
    item["height"] = o.height;
    item["mass"] = o.mass;
    item["x"] = o.pose.x;
    item["y"] = o.pose.y;
    item["yaw"] = o.pose.yaw;
    item["goal"] = o.goal;
    if (o.friction) item["friction"] = *o.friction;
    objects.push_back(std::move(item));
  }
  doc["objects"] = std::move(objects);
  return doc.dump(2) + "\n";
}

}  // namespace gf::sim
