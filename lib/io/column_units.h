#pragma once
// The unit of a result column read from its name, by the column conventions of a run's
// timeseries.csv (docs/outputs.md), a study's summary.csv and the curve tables. One table for
// the run's summary (sim: a metric's unit) and the plots (axis labels and legends).

#include <string>

namespace atb::io {

// The unit of the last dotted part of `column`: its suffix (_deg, _N, _Nm, _s, _ms, _mm, _m, _g,
// _J, _kg, _per_s, _m_per_s, _m_per_s2, _rad_per_s, _percent; percent_ as a prefix), or the unit of
// a known leaf (force, x, vx, ax, wx, alx, fx, mx, energy...); "" for a number without unit.
std::string findColumnUnit(const std::string& column);

// `leaf` without the unit suffix (or percent_ prefix) that findColumnUnit reads.
std::string stripColumnUnitSuffix(const std::string& leaf);

}  // namespace atb::io
