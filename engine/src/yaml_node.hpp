#pragma once
// The yaml-cpp side of input::Field (tie/engine/yaml_reader.hpp), private to tie_engine so that
// yaml-cpp stays out of the public headers.
#include <yaml-cpp/yaml.h>

#include <string>

#include "tie/engine/yaml_reader.hpp"

namespace tie::input {

struct Field::Node {
  YAML::Node value;
};

// The 1-based line of `node`, or `fallback` where yaml-cpp knows none (and for an empty value,
// which yaml-cpp marks at the next token).
int lineOfNode(const YAML::Node& node, int fallback);

inline Field makeField(const YAML::Node& node, std::string path, int line) {
  return Field(std::make_shared<const Field::Node>(Field::Node{node}), std::move(path), line);
}

}  // namespace tie::input
