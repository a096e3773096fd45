#pragma once
// The keys of a field list (the *_schema.h lists), in order, for checkKeys, the key of a member
// and a field's node.

#include <optional>
#include <string>
#include <vector>

#include "io/yaml_node.h"

namespace atb::io {

template <class Field>
std::vector<std::string> getFieldKeys(const std::vector<Field>& fields) {
    std::vector<std::string> keys;
    for (const Field& f : fields) keys.push_back(f.key);
    return keys;
}

// The key of the field of `fields` that holds `member` (a field list whose members are a variant).
template <class Field, class Member>
const std::string& getMemberKey(const std::vector<Field>& fields, Member member) {
    for (const Field& f : fields)
        if (f.member == decltype(f.member)(member)) return f.key;
    return fields.front().key;
}

// The field `key` of `node`, if given; a required field must be (else the error names it).
inline std::optional<YamlNode> findFieldNode(const YamlNode& node, const std::string& key,
                                             bool required) {
    return required ? std::optional<YamlNode>(node.at(key)) : node.find(key);
}

}  // namespace atb::io
