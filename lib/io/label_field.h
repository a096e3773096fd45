#pragma once
// A name or number of a record (a segment's name, number and mirror, a joint's segments, a
// muscle's section and note), one entry each in the record's list: the key, whether it is
// required and where it lives. The body and musculature loaders, the resolved writer and the
// tests' comparisons go through these lists, so a label is added to its record's list once.

#include <string>
#include <variant>
#include <vector>

#include "io/field_keys.h"
#include "io/yaml_node.h"

namespace atb::io {

template <class T>
struct LabelField {
    std::string key;
    // Else empty unless given; a text is then written only when not empty, a list always (an
    // empty list says none).
    bool required;
    // Nothing (std::monostate): the key is accepted as a comment for the reader, and not kept.
    std::variant<std::monostate, std::string T::*, int T::*, std::vector<std::string> T::*> member;
    bool names_segment = false;  // the name of a segment of the body, which the loader checks
    bool last = false;           // written after the record's other fields (a muscle's note)
};

// Reads the labels of `fields` that `node` gives into `value`; a required one missing is an error
// naming it.
template <class T>
void parseLabels(const YamlNode& node, const std::vector<LabelField<T>>& fields, T& value) {
    for (const LabelField<T>& f : fields) {
        if (std::holds_alternative<std::monostate>(f.member)) continue;
        const std::optional<YamlNode> n =
            f.required ? std::optional<YamlNode>(node.at(f.key)) : node.find(f.key);
        if (!n) continue;
        if (auto text = std::get_if<std::string T::*>(&f.member))
            value.*(*text) = n->asString();
        else if (auto number = std::get_if<int T::*>(&f.member))
            value.*(*number) = n->asInt();
        else
            value.*std::get<std::vector<std::string> T::*>(f.member) = n->asStringList();
    }
}

}  // namespace atb::io
