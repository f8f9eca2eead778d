#include "jl2p/util/yaml.hpp"

#include <algorithm>

#include "jl2p/util/read_file.hpp"
#include "jl2p/util/text.hpp"
#include "jl2p/util/utf8.hpp"

namespace jl2p {
namespace {

std::string format_location(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source;
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// The most values a document may hold with its aliases expanded: a few hundred bytes of nested
// aliases (a "billion laughs") would otherwise stand for billions of values, and every walk over
// them would run for minutes.
constexpr std::size_t kMaxExpandedValues = 1'000'000;
constexpr int kMaxDepth = 100;  // levels of nesting: configs use under 10

// InputError at the second occurrence of a key repeated in any map of the document (a repeated
// key would otherwise keep its first value and silently drop the other), at a key that is not a
// plain value (yaml-cpp would throw its own exception at the first look at it), and once the
// walk, aliases expanded, has visited more than kMaxExpandedValues values.
void reject_repeated_keys(const YAML::Node& node, const std::string& source,
                          const std::string& path, std::size_t& visited, int depth = 0) {
  if (++visited > kMaxExpandedValues) {
    throw InputError(source, "holds more than " + std::to_string(kMaxExpandedValues) +
                                 " values once its aliases (*name) are expanded: nested "
                                 "aliases are not a configuration");
  }
  // An alias inside its own anchor ("&a [*a]") makes the tree a cycle: bounded by the depth.
  if (depth > kMaxDepth) {
    throw InputError(format_location(source, node.Mark()),
                     "nested more than " + std::to_string(kMaxDepth) +
                         " levels deep (or an alias *name inside its own &name)");
  }
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      reject_repeated_keys(node[i], source, path + "[" + std::to_string(i) + "]", visited,
                           depth + 1);
    }
    return;
  }
  if (!node.IsMap()) return;
  std::vector<std::pair<std::string, YAML::Mark>> seen;
  for (const auto& item : node) {
    if (!item.first.IsScalar()) {  // "? [a, b]" or "? " with nothing: no configuration key
      throw InputError(
          format_location(source, item.first.Mark()) + (path.empty() ? "" : ": " + path),
          "a key must be a plain word, not a list, a map or nothing");
    }
    const std::string key = item.first.Scalar();
    const std::string child = path.empty() ? key : path + "." + key;
    for (const auto& [other, mark] : seen) {
      if (other == key && item.first.IsScalar()) {
        throw InputError(format_location(source, item.first.Mark()) + ": " + child,
                         "key '" + key + "' appears twice (first at line " +
                             std::to_string(mark.line + 1) + ")");
      }
    }
    seen.emplace_back(key, item.first.Mark());
    reject_repeated_keys(item.second, source, child, visited, depth + 1);
  }
}

}  // namespace

YamlNode::YamlNode(YAML::Node node, std::shared_ptr<const std::string> source, std::string key_path,
                   YAML::Mark mark)
    : node_(std::move(node)),
      source_(std::move(source)),
      key_path_(std::move(key_path)),
      mark_(mark) {}

YamlNode YamlNode::load_file(const std::filesystem::path& path) {
  return load_string(read_file(path), path.string());
}

YamlNode YamlNode::load_string(const std::string& text, const std::string& source_name) {
  auto source = std::make_shared<const std::string>(source_name);
  // yaml-cpp reads past a NUL byte as if it were not there: a file holding one is not text.
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n');
    throw InputError(source_name + ":" + std::to_string(line), "a NUL byte: not a text file");
  }
  try {
    YAML::Node root = YAML::Load(text);
    std::size_t visited = 0;
    reject_repeated_keys(root, *source, "", visited);
    const YAML::Mark mark = root.IsDefined() && !root.IsNull() ? root.Mark() : YAML::Mark();
    return YamlNode(root, source, "", mark);
  } catch (const YAML::Exception& e) {
    throw InputError(format_location(*source, e.mark), "invalid YAML: " + e.msg);
  }
}

bool YamlNode::has(std::string_view key) const {
  return node_.IsMap() && node_[std::string(key)].IsDefined();
}

std::optional<YamlNode> YamlNode::find(std::string_view key) const {
  if (!node_.IsMap()) {
    if (node_.IsNull()) return std::nullopt;  // an empty section: every key absent
    fail("expected a map with key '" + std::string(key) + "', got " + describe_found());
  }
  const YAML::Node child = node_[std::string(key)];
  if (!child.IsDefined()) return std::nullopt;
  const std::string path =
      key_path_.empty() ? std::string(key) : key_path_ + "." + std::string(key);
  return YamlNode(child, source_, path, child.Mark().is_null() ? mark_ : child.Mark());
}

YamlNode YamlNode::operator[](std::string_view key) const {
  auto child = find(key);
  if (!child) fail("missing required key '" + std::string(key) + "'");
  return *child;
}

std::vector<std::string> YamlNode::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& item : node_) out.push_back(item.first.as<std::string>());
  return out;
}

void YamlNode::expect_keys(std::span<const std::string_view> allowed) const {
  if (!node_.IsMap()) return;
  for (const auto& item : node_) {
    const std::string key = item.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    const std::string list = join(allowed);
    const std::string path = key_path_.empty() ? key : key_path_ + "." + key;
    throw InputError(format_location(*source_, item.first.Mark()) + ": " + path,
                     "unknown key '" + key + "' (expected one of: " + list + ")");
  }
}

std::size_t YamlNode::size() const {
  if (node_.IsNull()) return 0;
  if (!node_.IsSequence()) fail("expected a list, got " + describe_found());
  return node_.size();
}

YamlNode YamlNode::at(std::size_t index) const {
  if (index >= size()) {
    fail("index " + std::to_string(index) + " out of range (list has " + std::to_string(size()) +
         " entries)");
  }
  const YAML::Node child = node_[index];
  return YamlNode(child, source_, key_path_ + "[" + std::to_string(index) + "]",
                  child.Mark().is_null() ? mark_ : child.Mark());
}

std::vector<YamlNode> YamlNode::elements() const {
  std::vector<YamlNode> out;
  const std::size_t n = size();
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(i));
  return out;
}

std::string YamlNode::location() const {
  return format_location(*source_, mark_);
}

std::string YamlNode::where() const {
  return key_path_.empty() ? location() : location() + ": " + key_path_;
}

bool YamlNode::is_plain_number(bool integer) const {
  const std::string& text = node_.Scalar();
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i - start;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (!integer && i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (!integer && i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == text.size();
}

void YamlNode::check_text() const {
  const std::string& text = node_.Scalar();
  if (text.find('\0') != std::string::npos) fail("a NUL byte is not text");
  try {
    check_utf8(text, where());
  } catch (const InputError&) {
    fail("expected UTF-8 text, got bytes that are not");
  }
}

double YamlNode::number_in(double lowest, double highest, std::string_view unit) const {
  const double value = as<double>();
  if (!(value >= lowest && value <= highest)) {
    const std::string u = unit.empty() ? "" : " " + std::string(unit);
    fail("must be " + format_brief(lowest) + " to " + format_brief(highest) + u + ", got " +
         scalar_text());
  }
  return value;
}

int YamlNode::int_in(int lowest, int highest, std::string_view what) const {
  const int value = as<int>();
  if (value < lowest || value > highest) {
    fail(std::string(what) + " must be in [" + std::to_string(lowest) + ", " +
         std::to_string(highest) + "]");
  }
  return value;
}

void YamlNode::fail_unknown(std::string_view what, const std::string& name,
                            const std::vector<std::string_view>& expected) const {
  fail("unknown " + std::string(what) + " '" + name + "' (expected one of: " + join(expected) +
       ")");
}

void YamlNode::fail(const std::string& message) const {
  throw InputError(where(), message);
}

std::string YamlNode::scalar_text() const {
  std::string text = node_.Scalar();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

std::string YamlNode::describe_found() const {
  if (!node_.IsDefined()) return "nothing";
  switch (node_.Type()) {
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Scalar: return "'" + scalar_text() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "an undefined value";
  }
}

}  // namespace jl2p
