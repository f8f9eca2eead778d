#include "jl2p/data/annotations.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "jl2p/util/csv.hpp"
#include "jl2p/util/error.hpp"
#include "jl2p/util/json.hpp"
#include "jl2p/util/read_file.hpp"

namespace jl2p {
namespace {

using Json = nlohmann::json;

// Reads fields of one JSON object, naming "source: key.path" in every error.
class JsonFields {
 public:
  JsonFields(const Json& object, std::string where) : object_(object), where_(std::move(where)) {
    if (!object_.is_object())
      throw InputError(where_, "expected a JSON object, got " + std::string(object_.type_name()));
  }
  const Json* find(const char* key) const {
    const auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }
  const Json& required(const char* key) const {
    const Json* value = find(key);
    if (value == nullptr) throw InputError(where_, "missing key '" + std::string(key) + "'");
    return *value;
  }
  std::string path(const char* key) const { return where_ + "." + key; }
  std::string string(const char* key) const {
    const Json& value = required(key);
    if (!value.is_string())
      throw InputError(path(key), "expected a string, got " + std::string(value.type_name()));
    return value.get<std::string>();
  }
  double seconds(const char* key) const {
    const Json& value = required(key);
    if (!value.is_number())
      throw InputError(path(key),
                       "expected a number of seconds, got " + std::string(value.type_name()));
    const double s = value.get<double>();
    if (!std::isfinite(s) || s < 0)
      throw InputError(path(key), "time must be a finite number >= 0");
    return s;
  }
  const std::string& where() const { return where_; }

 private:
  const Json& object_;
  std::string where_;
};

template <typename Enum>
Enum enum_field(const JsonFields& fields, const char* key,
                std::optional<Enum> (*parse)(std::string_view), Enum fallback) {
  if (fields.find(key) == nullptr) return fallback;
  const std::string name = fields.string(key);
  const auto value = parse(name);
  if (!value) throw InputError(fields.path(key), "unknown value '" + name + "'");
  return *value;
}

// A clause's manner under the notation's key of its kind ("from": "floor", "pattern":
// "circles", "style": "overarm"); at most one of them, and a value of that kind.
Manner manner_field(const JsonFields& fields) {
  Manner manner = Manner::kNone;
  for (const char* key : {"from", "pattern", "style"}) {
    if (fields.find(key) == nullptr) continue;
    if (manner != Manner::kNone)
      throw InputError(fields.path(key), "a second manner (from, pattern, style)");
    manner = enum_field<Manner>(fields, key, parse_manner, Manner::kNone);
    if (manner == Manner::kNone || manner_key(manner) != key)
      throw InputError(fields.path(key), "unknown value '" + fields.string(key) + "'");
  }
  return manner;
}

Meaning parse_meaning(const Json& json, const std::string& where) {
  const JsonFields fields(json, where);
  const Json& clauses = fields.required("clauses");
  if (!clauses.is_array() || clauses.empty())
    throw InputError(fields.path("clauses"), "expected a non-empty array");
  Meaning meaning;
  for (std::size_t i = 0; i < clauses.size(); ++i) {
    const JsonFields clause_fields(clauses[i],
                                   fields.path("clauses") + "[" + std::to_string(i) + "]");
    Clause clause;
    const std::string action = clause_fields.string("action");
    const auto parsed = parse_action(action);
    if (!parsed) throw InputError(clause_fields.path("action"), "unknown action '" + action + "'");
    clause.action = *parsed;
    clause.direction =
        enum_field<Direction>(clause_fields, "direction", parse_direction, Direction::kNone);
    clause.speed = enum_field<Speed>(clause_fields, "speed", parse_speed, Speed::kNone);
    clause.side = enum_field<Side>(clause_fields, "side", parse_side, Side::kNone);
    clause.rotation =
        enum_field<Rotation>(clause_fields, "rotation", parse_rotation, Rotation::kNone);
    clause.manner = manner_field(clause_fields);
    if (const Json* count = clause_fields.find("count")) {
      if (!count->is_number_integer() || count->get<long long>() < 0 ||
          count->get<long long>() > 1000) {
        throw InputError(clause_fields.path("count"), "expected a whole number 0..1000");
      }
      clause.count = count->get<int>();
    }
    if (const Json* angle = clause_fields.find("angle_deg")) {
      if (!angle->is_number() || !std::isfinite(angle->get<double>())) {
        throw InputError(clause_fields.path("angle_deg"), "expected a finite number of degrees");
      }
      clause.angle_deg = angle->get<double>();
    }
    if (const Json* seconds = clause_fields.find("duration_s")) {
      if (!seconds->is_number() || !(seconds->get<double>() > 0) ||
          seconds->get<double>() > kMaxClauseSeconds) {
        throw InputError(clause_fields.path("duration_s"), "expected seconds above 0 and at most " +
                                                               format_number(kMaxClauseSeconds));
      }
      clause.duration_s = seconds->get<double>();
    }
    meaning.clauses.push_back(clause);
  }
  return meaning;
}

Json meaning_to_json(const Meaning& meaning) {
  Json clauses = Json::array();
  for (const Clause& clause : meaning.clauses) {
    Json c;
    c["action"] = std::string(action_name(clause.action));
    if (clause.direction != Direction::kNone)
      c["direction"] = std::string(direction_name(clause.direction));
    if (clause.speed != Speed::kNone) c["speed"] = std::string(speed_name(clause.speed));
    if (clause.count != 0) c["count"] = clause.count;
    if (clause.side != Side::kNone) c["side"] = std::string(side_name(clause.side));
    if (clause.angle_deg != 0) c["angle_deg"] = clause.angle_deg;
    if (clause.rotation != Rotation::kNone)
      c["rotation"] = std::string(rotation_name(clause.rotation));
    if (clause.duration_s != 0) c["duration_s"] = clause.duration_s;
    if (clause.manner != Manner::kNone)
      c[std::string(manner_key(clause.manner))] = std::string(manner_name(clause.manner));
    clauses.push_back(std::move(c));
  }
  return Json{{"clauses", std::move(clauses)}};
}

// {"clauses": [...], "frames": [[begin, end], ...]}: one frame range per clause, in order.
Performance parse_performance(const Json& json, const std::string& where) {
  Performance performance;
  performance.meaning = parse_meaning(json, where);
  const JsonFields fields(json, where);
  const Json& frames = fields.required("frames");
  if (!frames.is_array() || frames.size() != performance.meaning.clauses.size())
    throw InputError(fields.path("frames"), "expected one [begin, end] per clause");
  int previous_end = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Json& range = frames[i];
    const std::string at = fields.path("frames") + "[" + std::to_string(i) + "]";
    if (!range.is_array() || range.size() != 2 || !range[0].is_number_integer() ||
        !range[1].is_number_integer())
      throw InputError(at, "expected [begin, end] frame numbers");
    const long long begin = range[0].get<long long>(), end = range[1].get<long long>();
    if (begin < previous_end || end <= begin || end > std::numeric_limits<int>::max())
      throw InputError(at, "frames out of order");
    performance.frames.push_back({static_cast<int>(begin), static_cast<int>(end)});
    previous_end = static_cast<int>(end);
  }
  return performance;
}

Json performance_to_json(const Performance& performance) {
  Json json = meaning_to_json(performance.meaning);
  Json frames = Json::array();
  for (const ClauseFrames& f : performance.frames) frames.push_back({f.begin, f.end});
  json["frames"] = std::move(frames);
  return json;
}

}  // namespace

AnnotationTable parse_annotations(std::string_view json_text, const std::string& source) {
  const Json doc = parse_json(json_text, source);
  if (!doc.is_object()) throw InputError(source, "expected a JSON object of motions keyed by id");
  AnnotationTable table;
  for (const auto& [id, entry] : doc.items()) {
    const JsonFields fields(entry, source + ": " + id);
    AnnotatedMotion motion;
    motion.path = fields.find("path") != nullptr ? fields.string("path") : std::string();
    motion.duration_s = fields.seconds("duration");
    const Json& annotations = fields.required("annotations");
    if (!annotations.is_array()) throw InputError(fields.path("annotations"), "expected an array");
    for (std::size_t i = 0; i < annotations.size(); ++i) {
      const JsonFields a(annotations[i],
                         fields.path("annotations") + "[" + std::to_string(i) + "]");
      TextAnnotation annotation;
      annotation.seg_id =
          a.find("seg_id") != nullptr ? a.string("seg_id") : id + "_" + std::to_string(i);
      annotation.text = a.string("text");
      annotation.start_s = a.seconds("start");
      annotation.end_s = a.seconds("end");
      if (annotation.end_s < annotation.start_s) {
        throw InputError(a.path("end"), "ends before it starts (" +
                                            format_number(annotation.end_s) + " < " +
                                            format_number(annotation.start_s) + ")");
      }
      motion.annotations.push_back(std::move(annotation));
    }
    if (const Json* labels = fields.find("labels"))
      motion.meaning = parse_meaning(*labels, fields.path("labels"));
    if (const Json* performance = fields.find("performance"))
      motion.performance = parse_performance(*performance, fields.path("performance"));
    table.emplace(id, std::move(motion));
  }
  return table;
}

AnnotationTable load_annotations(const std::filesystem::path& path) {
  return parse_annotations(read_file(path), path.string());
}

std::string annotations_to_json(const AnnotationTable& table) {
  Json doc = Json::object();
  for (const auto& [id, motion] : table) {
    Json entry;
    entry["path"] = motion.path;
    entry["duration"] = motion.duration_s;
    Json annotations = Json::array();
    for (const auto& a : motion.annotations) {
      annotations.push_back(
          {{"seg_id", a.seg_id}, {"text", a.text}, {"start", a.start_s}, {"end", a.end_s}});
    }
    entry["annotations"] = std::move(annotations);
    if (motion.meaning) entry["labels"] = meaning_to_json(*motion.meaning);
    if (motion.performance) entry["performance"] = performance_to_json(*motion.performance);
    doc[id] = std::move(entry);
  }
  return doc.dump(1) + "\n";
}

}  // namespace jl2p
