#pragma once
// Strict readers for the study's own JSON files (trial records, the header, the task list): a
// value of the wrong type or range is a std::runtime_error naming it, never a cast (a float read
// as an integer, a negative number read as unsigned).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "tie/engine/limits.hpp"

namespace tie::study {

// Study files nest a few levels (a task list: tasks, chunk, task, planner, options); a deeper
// document (more than limits::kJsonDepth arrays and objects inside each other) is refused.
inline constexpr int kMaxJsonDepth = int(limits::kJsonDepth);
// The JSON text of one of the study's files. nlohmann's parser is iterative, but copying,
// comparing and printing a document recurse once per level, so a document nested deeper than
// kMaxJsonDepth levels is a std::runtime_error ("nested deeper than 32 levels") here instead of a
// stack overflow later; malformed text is nlohmann's exception.
nlohmann::json parseDocument(const std::string& text);

// j[name]; "missing field 'name'" if j is not an object or has no such member.
const nlohmann::json& field(const nlohmann::json& j, const char* name);
// "field 'name'", as the readers below name a value.
std::string fieldName(const char* name);

double realValue(const nlohmann::json& j, const std::string& what);
std::uint64_t unsignedValue(const nlohmann::json& j, const std::string& what);
// An integer from min to max.
int intValue(const nlohmann::json& j, const std::string& what, int min, int max);
std::string textValue(const nlohmann::json& j, const std::string& what);
bool boolValue(const nlohmann::json& j, const std::string& what);
const nlohmann::json& arrayValue(const nlohmann::json& j, const std::string& what);

}  // namespace tie::study
