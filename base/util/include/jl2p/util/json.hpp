// Parsing a JSON text with jl2p's errors (header-only: nlohmann-json is a dependency of each
// library that reads JSON, not of every user of base).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "jl2p/util/error.hpp"

namespace jl2p {

// `text` as JSON. InputError naming `source` for bad syntax ("parse error at line 3, column
// 5: ...") and for a number no double holds ("number overflow parsing '1e400'").
inline nlohmann::json parse_json(std::string_view text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line 3, ...".
    std::string message = e.what();
    if (const auto start = message.find("] "); start != std::string::npos)
      message = message.substr(start + 2);
    throw InputError(source, "invalid JSON: " + message);
  }
}

}  // namespace jl2p
