#pragma once
// The sensitivity study's comparison (report VII.B), from the files a
// run left in DIR/<study>/ (summary.csv and curves/), so it is the same after a resume:
//   force_vs_angle_<muscle>.csv  every case's force on the common angle grid
//   deviation.csv                per muscle and case, average and maximum percentage deviation
//                                from the control over the common angle range, with per-case
//                                and overall rows (muscle "all")

#include <string>
#include <vector>

#include "study/force_angle_curve.h"
#include "study/study.h"

namespace atb::study {

struct MuscleDeviation {
    std::string muscle;   // "all": over the muscles
    std::string case_id;  // "all": over the cases other than the control
    Deviation deviation;
};

struct SensitivityResult {
    SweepRange covered;  // the angles every compared case covers, as s = direction * angle
    SweepRange range;    // the part compared: `covered` within the study's angle_range
    std::vector<std::string> compared_cases;  // besides the control
    std::vector<MuscleDeviation> rows;        // per muscle and case, then per case, then overall
    std::vector<std::string> notes;           // cases left out and why
};

// Throws std::runtime_error if the control has no usable curve.
SensitivityResult analyseSensitivity(const Study& study, const std::string& folder);

// The table as printed, next to the report's values.
std::string formatSensitivityTable(const Study& study, const SensitivityResult& result);

}  // namespace atb::study
