#include "io/column_units.h"

#include <map>
#include <utility>
#include <vector>

namespace atb::io {

namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
    return text.size() > suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Unit suffixes of names (metrics, curve columns, segment angles), longest first.
const std::pair<const char*, const char*> kSuffixUnits[] = {
    {"_m_per_s2", "m/s^2"},
    {"_rad_per_s", "rad/s"},
    {"_m_per_s", "m/s"},
    {"_percent", "%"},
    {"_kg", "kg"},
    {"_per_s", "1/s"},
    {"_deg", "deg"},
    {"_Nm", "N m"},
    {"_mm", "mm"},
    {"_ms", "ms"},
    {"_N", "N"},
    {"_J", "J"},
    {"_m", "m"},
    {"_s", "s"},
    {"_g", "g"},
};

// The leaves of timeseries.csv whose unit the name does not carry, by unit.
const std::map<std::string, std::string>& getLeafUnits() {
    static const std::map<std::string, std::string> units = [] {
        const std::pair<const char*, std::vector<const char*>> byUnit[] = {
            {"N", {"force", "max_force", "first_force", "last_force", "fx", "fy", "fz"}},
            {"N m", {"muscle_torque", "passive_torque", "mx", "my", "mz"}},
            {"m", {"length", "deflection", "x", "y", "z"}},
            {"m/s", {"vx", "vy", "vz"}},
            {"m/s^2", {"ax", "ay", "az"}},
            {"rad/s", {"wx", "wy", "wz"}},
            {"rad/s^2", {"alx", "aly", "alz"}},
            {"1/s", {"strain_rate"}},
            {"s", {"time", "time_past_endurance"}},
            {"J", {"work", "kinetic", "potential", "muscle_work"}},
        };
        std::map<std::string, std::string> map;
        for (const auto& [unit, leaves] : byUnit)
            for (const char* leaf : leaves) map[leaf] = unit;
        return map;
    }();
    return units;
}

}  // namespace

std::string findColumnUnit(const std::string& column) {
    const std::string::size_type dot = column.rfind('.');
    const std::string leaf = dot == std::string::npos ? column : column.substr(dot + 1);
    const auto known = getLeafUnits().find(leaf);
    if (known != getLeafUnits().end()) return known->second;
    for (const auto& [suffix, unit] : kSuffixUnits)
        if (endsWith(leaf, suffix)) return unit;
    if (leaf.rfind("percent_", 0) == 0) return "%";
    return "";
}

std::string stripColumnUnitSuffix(const std::string& leaf) {
    for (const auto& [suffix, unit] : kSuffixUnits)
        if (endsWith(leaf, suffix)) return leaf.substr(0, leaf.size() - std::string(suffix).size());
    if (leaf.rfind("percent_", 0) == 0) return leaf.substr(8);
    return leaf;
}

}  // namespace atb::io
