#include "plot/column_labels.h"

#include <map>

#include "io/column_units.h"

namespace atb::plot {

namespace {

std::vector<std::string> splitDots(const std::string& text) {
    std::vector<std::string> parts;
    std::string::size_type start = 0;
    for (;;) {
        const std::string::size_type dot = text.find('.', start);
        parts.push_back(text.substr(start, dot - start));
        if (dot == std::string::npos) return parts;
        start = dot + 1;
    }
}

// Words for the leaves whose name is an abbreviation.
const std::map<std::string, std::string>& getLeafWords() {
    static const std::map<std::string, std::string> words{
        {"recruitment", "recruitment n"},
        {"activation", "activation g"},
        {"f", "F/FSCALE"},
        {"latched", "clasp-knife latch"},
        {"kinetic", "kinetic energy"},
        {"potential", "potential energy"},
        {"muscle_work", "muscle work"},
        {"points_on_path", "points on path"},
        {"strain_rate", "strain rate"},
    };
    return words;
}

}  // namespace

std::string describeLeaf(const std::string& column) {
    const std::string leaf = splitDots(column).back();
    const auto word = getLeafWords().find(leaf);
    if (word != getLeafWords().end()) return word->second;
    std::string text = io::stripColumnUnitSuffix(leaf);
    return text.empty() ? leaf : text;
}

ColumnLabel describeColumn(const std::string& column) {
    const std::vector<std::string> parts = splitDots(column);
    const std::string leaf = describeLeaf(column);
    std::string quantity;
    if (parts.size() >= 2) {
        // kind.object[.reference].leaf: the object, then the leaf, then "in/rel." the reference
        const std::string& kind = parts[0];
        quantity = parts[1] + " " + leaf;
        if (parts.size() >= 4 && kind == "angular")
            quantity += " rel. " + parts[2];
        else if (parts.size() >= 4 && kind == "joint_load")
            quantity += " in " + parts[2] + " axes";
        else if (parts.size() >= 4)
            quantity = parts[1] + " " + parts[2] + " " + leaf;
        if (kind == "energy") quantity = leaf;
        if (kind == "group") quantity = parts[1] + " (group) " + leaf;
    } else {
        quantity = leaf;
    }
    return {quantity, io::findColumnUnit(column)};
}

std::string formatAxisLabel(const ColumnLabel& label) {
    return label.quantity + " (" + (label.unit.empty() ? "-" : label.unit) + ")";
}

}  // namespace atb::plot
