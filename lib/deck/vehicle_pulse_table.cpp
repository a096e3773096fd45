#include "deck/vehicle_pulse_table.h"

#include <cmath>

#include "deck/deck_units.h"

namespace atb::deck {

namespace {

// C.3 with the last value repeated once when NATAB is even.
std::vector<double> getOddTable(const VehicleCards& c) {
    std::vector<double> a = c.table;
    if (a.size() % 2 == 0) a.push_back(a.back());
    return a;
}

}  // namespace

Function1D makeVehiclePulseTable(const VehicleCards& c, double g_m_per_s2, double time_s) {
    std::vector<double> a = getOddTable(c);
    if (a.size() == 1) a.resize(3, a.front());
    Function1D f;
    f.kind = Function1D::Kind::QuadraticTable;
    for (std::size_t i = 0; i < a.size(); ++i)
        f.points.emplace_back((c.table_start + static_cast<double>(i) * c.table_step) * time_s,
                              a[i] * g_m_per_s2);
    return f;
}

Vector3 calcPulseDirection(const VehicleCards& c) {
    const double a1 = toRadians(c.angle[0]), a2 = toRadians(c.angle[1]);
    return {std::cos(a1) * std::cos(a2), std::sin(a1) * std::cos(a2), std::sin(a2)};
}

}  // namespace atb::deck
