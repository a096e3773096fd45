// lib/deck/vehicle_pulse_table.h: ATB option 2's quadratic interpolation through point triples,
// its direction, and its resampling onto a linear table.

#include <gtest/gtest.h>

#include <cmath>

#include "deck/vehicle_pulse_table.h"
#include "env/function1d.h"

namespace atb::deck {
namespace {

VehicleCards makeTable(std::vector<double> table, double step) {
    VehicleCards c;
    c.table = std::move(table);
    c.table_size = static_cast<int>(c.table.size());
    c.table_step = step;
    return c;
}

// Verify the Lagrange quadratic through (1, 2, 3), (3, 4, 5) against hand values, the repeated last
// value for an even NATAB, and the hold after the last point.
TEST(DeckVehiclePulse, InterpolatesThroughTriples) {
    const VehicleCards c = makeTable({0, 1, 4, 9}, 0.01);    // -> 0, 1, 4, 9, 9
    EXPECT_DOUBLE_EQ(evaluateVehicleTable(c, 0.005), 0.25);  // u^2 on the first triple
    EXPECT_DOUBLE_EQ(evaluateVehicleTable(c, 0.015), 2.25);
    EXPECT_NEAR(evaluateVehicleTable(c, 0.025), 7.125, 1e-12);  // through 4, 9, 9
    EXPECT_DOUBLE_EQ(evaluateVehicleTable(c, 0.04), 9);
    EXPECT_DOUBLE_EQ(evaluateVehicleTable(c, 1.0), 9);
}

// Verify a ramp-and-hold table (lat2g.lin) keeps only its corners and is exact.
TEST(DeckVehiclePulse, StraightTriplesAreExact) {
    std::vector<double> table{0, 1};
    table.resize(65, 2.0);
    const ResampledPulse r = resampleVehiclePulse(makeTable(table, 0.005), 9.8, 1);
    EXPECT_EQ(r.max_deviation_g, 0);
    ASSERT_EQ(r.table.points.size(), 3u);
    EXPECT_DOUBLE_EQ(r.table.points[1].first, 0.01);
    EXPECT_DOUBLE_EQ(r.table.points[1].second, 19.6);
    EXPECT_DOUBLE_EQ(r.table.points[2].first, 0.32);
}

// Verify a curved table is resampled within a small deviation, exact at the table points.
TEST(DeckVehiclePulse, CurvedTablesAreResampledClosely) {
    const VehicleCards c = makeTable(
            {0.03, 0.1, 0.0, 0.55, 1.76, 2.22, 2.75, 3.67, 4.61, 5.65, 6.59, 7.46, 8.38}, 0.004);
    const ResampledPulse r = resampleVehiclePulse(c, 1, 1);
    EXPECT_GT(r.max_deviation_g, 0);
    EXPECT_LT(r.max_deviation_g, 0.01);
    for (int i = 0; i < 13; ++i)
        EXPECT_NEAR(env::evaluateFunction(r.table, 0.004 * i), c.table[i], 1e-12) << i;
    for (double t = 0; t < 0.06; t += 0.0001)
        EXPECT_NEAR(env::evaluateFunction(r.table, t), evaluateVehicleTable(c, t),
                    1.001 * r.max_deviation_g + 1e-12)
                << t;
}

// Verify AX = (cos a1 cos a2, sin a1 cos a2, sin a2): ANGLE(1) = -90 deg points along -y.
TEST(DeckVehiclePulse, DirectionFromTheAngles) {
    VehicleCards c;
    c.angle = {-90, 0, 0};
    const Vector3 ax = calcPulseDirection(c);
    EXPECT_NEAR(ax[0], 0, 1e-15);
    EXPECT_DOUBLE_EQ(ax[1], -1);
    c.angle = {0, 30, 0};
    EXPECT_DOUBLE_EQ(calcPulseDirection(c)[2], 0.5);
}

}  // namespace
}  // namespace atb::deck
