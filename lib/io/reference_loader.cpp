#include "io/reference_loader.h"

#include "compare/reference_table.h"
#include "io/did_you_mean.h"
#include "io/experiment_schema.h"
#include "io/input_error.h"

namespace atb::io {

compare::ReferenceSpec parseReference(const YamlNode& node) {
    const ReferenceKeys& keys = getReferenceKeys();
    node.checkKeys(keys.getAll());
    const YamlNode file = node.at(keys.file);
    compare::ReferenceSpec spec{file.resolveRelativePath(file.asString()), {}};
    compare::CurveTable table;
    try {
        table = compare::readReferenceTable(spec.file);
    } catch (const InputError& e) {
        file.fail(e.what());
    }
    if (auto map = node.find(keys.map)) {
        for (const auto& [column, value] : map->entries()) {
            const compare::ColumnPairing pairing =
                compare::parseReferenceColumn(column, value.asString(), value.location());
            if (table.findColumn(pairing.reference_column) < 0)
                value.fail(spec.file + " has no column '" + pairing.reference_column + "'" +
                           didYouMean(pairing.reference_column, table.columns));
            spec.pairings.push_back(pairing);
        }
    }
    return spec;
}

std::vector<compare::ReferenceSpec> parseReferences(const YamlNode& node) {
    std::vector<compare::ReferenceSpec> out;
    for (const YamlNode& r : node.elements()) out.push_back(parseReference(r));
    return out;
}

}  // namespace atb::io
