#include "tie/study/json_fields.hpp"

#include <stdexcept>
#include <string>

namespace tie::study {
namespace {

[[noreturn]] void malformed(const std::string& what, const std::string& expected) {
  throw std::runtime_error(what + ": not " + expected);
}

}  // namespace

nlohmann::json parseDocument(const std::string& text) {
  using nlohmann::json;
  // `depth` counts the arrays and objects around the event: a container that starts at depth
  // kMaxJsonDepth would be level kMaxJsonDepth + 1.
  return json::parse(text, [](int depth, json::parse_event_t event, json&) {
    const bool opens =
        event == json::parse_event_t::array_start || event == json::parse_event_t::object_start;
    if (opens && depth >= kMaxJsonDepth)
      throw std::runtime_error("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return true;
  });
}

const nlohmann::json& field(const nlohmann::json& j, const char* name) {
  if (!j.is_object()) throw std::runtime_error("not a JSON object");
  if (!j.contains(name)) throw std::runtime_error(std::string("missing field '") + name + "'");
  return j.at(name);
}

std::string fieldName(const char* name) {
  return std::string("field '") + name + "'";
}

double realValue(const nlohmann::json& j, const std::string& what) {
  if (!j.is_number()) malformed(what, "a number");
  return j.get<double>();
}

std::uint64_t unsignedValue(const nlohmann::json& j, const std::string& what) {
  if (!j.is_number_unsigned()) malformed(what, "a non-negative integer");
  return j.get<std::uint64_t>();
}

int intValue(const nlohmann::json& j, const std::string& what, int min, int max) {
  const std::string range = "an integer from " + std::to_string(min) + " to " + std::to_string(max);
  if (!j.is_number_integer()) malformed(what, range);
  if (j.is_number_unsigned()) {
    const std::uint64_t v = j.get<std::uint64_t>();
    if (max < 0 || v > std::uint64_t(max) || (min > 0 && v < std::uint64_t(min)))
      malformed(what, range);
    return int(v);
  }
  const std::int64_t v = j.get<std::int64_t>();
  if (v < min || v > max) malformed(what, range);
  return int(v);
}

std::string textValue(const nlohmann::json& j, const std::string& what) {
  if (!j.is_string()) malformed(what, "a string");
  return j.get<std::string>();
}

bool boolValue(const nlohmann::json& j, const std::string& what) {
  if (!j.is_boolean()) malformed(what, "true or false");
  return j.get<bool>();
}

const nlohmann::json& arrayValue(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array()) malformed(what, "an array");
  return j;
}

}  // namespace tie::study
