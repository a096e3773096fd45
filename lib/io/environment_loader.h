#pragma once
// The experiment's `environment:` section -> Environment (SI): named functions with their units,
// planes, plane contacts, belts, the vehicle pulse and the segments fixed in the vehicle.

#include "io/yaml_node.h"
#include "model/body.h"
#include "model/environment.h"

namespace atb::io {

Environment loadEnvironment(const YamlNode& node, const Body& body);

}  // namespace atb::io
