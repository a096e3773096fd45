#pragma once
// Fatigue: how long a force can be held (eq. 55, fitted to Rohmert 1960) and how strength decays
// afterwards (eq. 56, Petrofsky 1982), with the decisions of docs/muscle-model.md
// section 5. Forces are normalised by FSCALE.

namespace atb::muscle {

struct FatigueParams {
    // Forces at or below this fraction of FSCALE are held indefinitely (eq. 55's asymptote) and
    // fatigue never lowers a force below it.
    double indefinite_hold_force = 0.15;
    // Eq. 55: T_end = numerator / (100 f - offset)^exponent - shift, at least minimum.
    double endurance_numerator_s = 1236.5;
    double endurance_offset_percent = 15;
    double endurance_exponent = 0.618;
    double endurance_shift_s = 72.5;
    double minimum_endurance_s = 6.9;  // the fitted value at 100 % (6.8987 s), rounded
    // Eq. 56: %F = c0 - c1 T + c2 T^2, T in minutes past endurance.
    double decay_c0_percent = 98.1;
    double decay_c1_percent_per_min = 23.9;
    double decay_c2_percent_per_min2 = 1.9;
};

// Eq. 55: the time in s for which the normalised force f = F/FSCALE can be held,
// T_end = 1236.5 / (100 f - 15)^0.618 - 72.5, at least 6.9 s; +infinity for f <= 0.15.
// Decreasing in f: 384.83 s at 20 %, 64.89 s at 50 %, 6.9 s from 100 % up.
double calcEnduranceTime(double f, const FatigueParams& p = {});

// Eq. 56: the factor (98.1 - 23.9 T + 1.9 T^2) / 100 on the force, T in minutes past
// endurance. The parabola has its vertex at T = 23.9 / 3.8 = 6.289 min (factor 0.2294); the
// factor is held there for later T instead of rising again. T < 0 counts as T = 0.
double calcPostEnduranceFactor(double minutes_past_endurance, const FatigueParams& p = {});

// The fatigued normalised force: f times eq. 56's factor, never below 0.15. f is returned
// unchanged while f <= 0.15 or seconds_past_endurance <= 0 (listing: IF(TIME.LE.TEND)).
double applyFatigue(double f, double seconds_past_endurance, const FatigueParams& p = {});

}  // namespace atb::muscle
