#pragma once
// bodies/*.yaml -> Body (SI). Validates every value once, naming file, line and field.

#include <string>

#include "io/yaml_node.h"
#include "model/body.h"

namespace atb::io {

Body loadBody(const YamlNode& root);
Body loadBodyFile(const std::string& path);

}  // namespace atb::io
