#pragma once
// A muscle's force against a joint angle, compared between cases on a common angle grid (report
// VII.B, Figs. 18-20: force against included elbow angle).

#include <optional>
#include <vector>

namespace atb::study {

// The first sweep of a motion: from the start until the angle is farthest from its start, the
// samples that carry the angle further in the direction of motion, so that force is a function
// of angle. Stored against s = direction * angle, which increases.
struct ForceAngleCurve {
    int direction = 1;  // +1 the angle increases, -1 it decreases
    std::vector<double> s;
    std::vector<double> force;

    bool isEmpty() const { return s.size() < 2; }
};

ForceAngleCurve extractFirstSweep(const std::vector<double>& angle,
                                  const std::vector<double>& force);

// Linear interpolation at s (clamped to the curve's ends).
double interpolateForce(const ForceAngleCurve& curve, double s);

// The range of s that every curve covers: [latest start, earliest end]; nothing if the curves
// move in different directions or do not overlap.
struct SweepRange {
    int direction = 1;
    double from_s = 0;
    double to_s = 0;
};
std::optional<SweepRange> findCommonRange(const std::vector<const ForceAngleCurve*>& curves);

// `points` >= 2 evenly spaced values of s from range.from_s to range.to_s.
std::vector<double> makeGrid(const SweepRange& range, int points);

// 100 |F - F_control| / |F_control| over the grid (points where the control's force is 0 are
// left out): its mean and maximum.
struct Deviation {
    double average_percent = 0;
    double max_percent = 0;
};
Deviation calcDeviation(const ForceAngleCurve& curve, const ForceAngleCurve& control,
                        const std::vector<double>& grid);

}  // namespace atb::study
