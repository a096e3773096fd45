#pragma once
// The quantities a user asks of a run first, read from its time series by the column names
// (docs/outputs-summary.md): the peak force of every belt, plane contact and segment contact, the
// peak resultant of every accelerometer, each muscle's peak force, and the head's peak and final
// displacement. Values in the columns' units (SI; accelerometers in g).

#include <optional>
#include <string>
#include <vector>

#include "sim/peak_place.h"
#include "sim/time_series.h"

namespace atb::sim {

struct Peak {
    std::string name;  // the belt, "plane.segment", "segment.other", the accelerometer, the muscle
    std::string column;  // the time-series column it is read from
    std::string unit;    // "N" or "g"
    double value = 0;
    double time_s = 0;
    PeakPlace place = PeakPlace::Inside;
};

// The head's centre of mass relative to the vehicle, from its position at the first sample.
struct Displacement {
    std::string segment;
    std::string columns;  // where it is read: "segment.H.x, .y, .z" or "poses.csv seg.H.x, .y, .z"
    double peak_m = 0;    // the largest distance from the start
    double peak_time_s = 0;
    PeakPlace peak_place = PeakPlace::Inside;
    double final_m = 0;                 // the distance at the last sample
    double final_xyz_m[3] = {0, 0, 0};  // its components in the vehicle's axes
    double final_time_s = 0;
};

struct RunPeaks {
    std::vector<Peak> belts;
    std::vector<Peak> plane_contacts;
    std::vector<Peak> segment_contacts;
    std::vector<Peak> accelerometers;
    std::vector<Peak> muscles;
    std::optional<Displacement> head;  // when segment H is recorded or simulated
};

// Empty lists (and no head) for a series without rows. The head's displacement is read from the
// series' segment.H.x|y|z (outputs.segments); without them, when H is one of
// `simulated_segments`, from the run's poses (poses.csv's seg.H.x|y|z, the same centre of mass in
// the vehicle frame), so that an imported deck, whose H cards record points, still has it. A
// head that is not simulated has none: it stays where the posture puts it.
RunPeaks findRunPeaks(const TimeSeries& series, const TimeSeries& poses = {},
                      const std::vector<std::string>& simulated_segments = {});

}  // namespace atb::sim
