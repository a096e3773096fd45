#pragma once
// The vehicle acceleration of ATB option 2 (C.2.a, C.3; spec "C cards"): a table A_i in G at
// t_i = AT0 + (i-1) ADT, the last value repeated once if NATAB is even, interpolated by a
// quadratic (Lagrange) through the triples (1, 2, 3), (3, 4, 5), ..., and held after the last
// point. The vehicle acceleration is -G A(t) AX.

#include "deck/deck.h"
#include "model/environment.h"

namespace atb::deck {

// A(t) in G as ATB interpolates it. t is taken from AT0 for both the choice of the triple and
// the local coordinate (ATB uses t - AT0 for the first and t for the second: the same for
// AT0 = 0, the only case the decks have); A(t) = A_1 before AT0.
double evaluateVehicleTable(const VehicleCards& c, double t);

struct ResampledPulse {
    Function1D table;            // G A(t) in m/s^2 against t in s, linear between its points
    double max_deviation_g = 0;  // largest |linear - quadratic| found, in G
    int samples_per_step = 0;    // table points per ADT within curved triples
};

// The quadratic interpolation resampled onto a linear table: triples whose three points lie on
// a line keep only their ends (exact), curved triples get `samples_per_step` points per ADT;
// points on a straight line through their neighbours are dropped. `g_m_per_s2` is the deck's
// 1 g and `time_s` its time unit.
ResampledPulse resampleVehiclePulse(const VehicleCards& c, double g_m_per_s2, double time_s,
                                    int samples_per_step = 8);

// AX = (cos a1 cos a2, sin a1 cos a2, sin a2) of ANGLE(1), ANGLE(2) in degrees.
Vector3 calcPulseDirection(const VehicleCards& c);

}  // namespace atb::deck
