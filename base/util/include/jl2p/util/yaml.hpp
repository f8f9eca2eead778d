// Reading YAML configuration with errors that point at the culprit.
//
// A YamlNode is a yaml-cpp node that remembers its file and its key path from the document
// root ("joints[3].limits.lower"), so that every error reads
//   config/robots/arm.yaml:12:7: joints[3].limits.lower: expected a number, got 'fast'
// and is thrown as an InputError (exit code 2). Numbers must be finite: NaN and infinities in a
// configuration are always a mistake.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "jl2p/util/error.hpp"

namespace jl2p {

class YamlNode {
 public:
  // Parses a file; a missing file or a syntax error is an InputError naming file:line:column.
  static YamlNode load_file(const std::filesystem::path& path);
  // Parses text; `source_name` stands for the file name in messages.
  static YamlNode load_string(const std::string& text, const std::string& source_name);

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return node_.IsNull(); }

  // Map access. operator[] requires the key; find() returns nothing when it is absent.
  bool has(std::string_view key) const;
  YamlNode operator[](std::string_view key) const;
  std::optional<YamlNode> find(std::string_view key) const;
  std::vector<std::string> keys() const;
  // Rejects keys outside `allowed` (catches typos such as "veloctiy" that would otherwise be
  // silently ignored and leave a default in force).
  void expect_keys(std::span<const std::string_view> allowed) const;
  void expect_keys(std::initializer_list<std::string_view> allowed) const {
    expect_keys(std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }

  // Sequence access (a map or scalar here is an error naming this node).
  std::size_t size() const;
  YamlNode at(std::size_t index) const;
  std::vector<YamlNode> elements() const;

  // Scalar conversion; a wrong type names the node and what was found.
  template <typename T>
  T as() const;
  template <typename T>
  T get(std::string_view key) const {
    return (*this)[key].as<T>();
  }
  template <typename T>
  T get_or(std::string_view key, T fallback) const {
    const auto child = find(key);
    return child ? child->as<T>() : fallback;
  }

  // A number within [lowest, highest] (`unit` for the message: "m", "mm", "" ...); a value out
  // of range fails naming the node, the range and the value.
  double number_in(double lowest, double highest, std::string_view unit) const;
  double number_in_or(std::string_view key, double fallback, double lowest, double highest,
                      std::string_view unit) const {
    const auto child = find(key);
    return child ? child->number_in(lowest, highest, unit) : fallback;
  }

  // An integer within [lowest, highest]; `what` names it in the message ("slave id").
  int int_in(int lowest, int highest, std::string_view what) const;

  // One of a fixed set of names, e.g. node.one_of<StopMode>("stop_mode", {{"hold", kHold}});
  // another name fails listing the expected ones.
  template <typename T>
  T one_of(std::string_view what, std::initializer_list<std::pair<const char*, T>> choices) const {
    const auto name = as<std::string>();
    std::vector<std::string_view> expected;
    for (const auto& [choice, value] : choices) {
      if (name == choice) return value;
      expected.emplace_back(choice);
    }
    fail_unknown(what, name, expected);
  }

  // "file:line:column" of this node (1-based), and its key path from the root.
  std::string location() const;
  const std::string& key_path() const { return key_path_; }
  // "file:line:column: key.path" for messages about this node.
  std::string where() const;
  // Throws an InputError about this node.
  [[noreturn]] void fail(const std::string& message) const;
  // Fails as "unknown <what> '<name>' (expected one of: <expected>)".
  [[noreturn]] void fail_unknown(std::string_view what, const std::string& name,
                                 const std::vector<std::string_view>& expected) const;

  const YAML::Node& raw() const { return node_; }

 private:
  YamlNode(YAML::Node node, std::shared_ptr<const std::string> source, std::string key_path,
           YAML::Mark mark);
  std::string describe_found() const;
  // Digits as a person writes them (an optional sign, decimals and exponent unless `integer`):
  // not YAML's 0x10, 0o17, 1_000 or .inf.
  bool is_plain_number(bool integer) const;
  // Fails unless the scalar is UTF-8 text without NUL bytes (a name is printed and drawn).
  void check_text() const;
  std::string scalar_text() const;

  YAML::Node node_;
  std::shared_ptr<const std::string> source_;  // file name, shared by all nodes of a document
  std::string key_path_;
  YAML::Mark mark_;
};

template <typename T>
T YamlNode::as() const {
  if constexpr (std::is_same_v<T, std::string>) {
    if (!node_.IsScalar()) fail("expected a string, got " + describe_found());
    check_text();
    return node_.Scalar();
  } else if constexpr (std::is_same_v<T, bool>) {
    bool value = false;
    if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, value)) {
      fail("expected true or false, got " + describe_found());
    }
    return value;
  } else if constexpr (std::is_integral_v<T>) {
    T value{};
    if (!node_.IsScalar() || !is_plain_number(true) || !YAML::convert<T>::decode(node_, value)) {
      fail(std::string("expected ") +
           (std::is_signed_v<T> ? "an integer" : "a non-negative integer") + ", got " +
           describe_found());
    }
    return value;
  } else if constexpr (std::is_floating_point_v<T>) {
    T value{};
    if (!node_.IsScalar() || !YAML::convert<T>::decode(node_, value)) {
      fail("expected a number, got " + describe_found());
    }
    if (!std::isfinite(value)) fail("expected a finite number, got " + describe_found());
    if (!is_plain_number(false))
      fail("expected a number in decimal digits, got " + describe_found());
    return value;
  } else if constexpr (requires(T v) { v.push_back(std::declval<typename T::value_type>()); }) {
    if (!node_.IsSequence()) fail("expected a list, got " + describe_found());
    T out;
    for (std::size_t i = 0; i < node_.size(); ++i) {
      out.push_back(at(i).template as<typename T::value_type>());
    }
    return out;
  } else {
    static_assert(sizeof(T) == 0, "YamlNode::as<T>: unsupported type");
  }
}

}  // namespace jl2p
