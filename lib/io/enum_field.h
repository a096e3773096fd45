#pragma once
// A field spelled by a name of a model enum's table (model/enum_names.h): the key, the table,
// what an error calls it and where it lives. The loaders, the resolved writer and the tests'
// comparisons go through it, so the key and its table are named once.

#include <string>

#include "io/enum_parse.h"

namespace atb::io {

template <class T, class E>
struct EnumField {
    std::string key;
    const EnumNames<E>& (*getNames)();
    std::string what;  // e.g. "joint type": "unknown joint type 'x'; known: ball, pin"
    bool required;     // else the member's default unless given
    E T::*member;
};

template <class T, class E>
void parseEnumField(const YamlNode& node, const EnumField<T, E>& f, T& value) {
    const std::optional<YamlNode> n =
        f.required ? std::optional<YamlNode>(node.at(f.key)) : node.find(f.key);
    if (n) value.*f.member = parseEnum(*n, f.getNames(), f.what);
}

template <class T, class E>
const std::string& getEnumFieldName(const EnumField<T, E>& f, const T& value) {
    return getEnumName(f.getNames(), value.*f.member);
}

}  // namespace atb::io
