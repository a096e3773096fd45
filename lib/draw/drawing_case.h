#pragma once
// A run's drawing data read back from its result folder (docs/drawing.md): geometry.json, the
// poses (poses.csv) and the time series (timeseries.csv, for the muscle forces and metrics).
// A folder written before these files existed is refused with an InputError saying so.

#include <string>
#include <vector>

#include "simbody_headers.h"

#include "sim/time_series.h"

namespace atb::draw {

// A point fixed in a segment frame, or in the vehicle (segment "vehicle").
struct FixedPoint {
    std::string segment;
    SimTK::Vec3 p_S{0};
};

struct SegmentShape {
    std::string name;
    SimTK::Vec3 semi_axes{0};
    SimTK::Vec3 p_S_center{0};
    SimTK::Rotation R_SE;  // the ellipsoid's axes in the segment frame
};

// A bounded plane's four corners in order round it, an unbounded plane's three defining points.
struct PlaneShape {
    std::string name;
    std::string segment;
    bool bounded = true;
    std::vector<SimTK::Vec3> points_S;
};

struct BeltShape {
    std::string name;
    std::vector<FixedPoint> points;
};

struct MuscleShape {
    std::string id;
    std::string force_column;  // in timeseries.csv
    std::vector<FixedPoint> path;
};

struct Geometry {
    std::string experiment;
    std::vector<SegmentShape> segments;
    std::vector<PlaneShape> planes;
    std::vector<BeltShape> belts;
    std::vector<MuscleShape> muscles;
};

struct DrawingCase {
    std::string folder;
    std::string geometry_json;  // the file's text, as written by the run
    Geometry geometry;
    sim::TimeSeries poses;
    sim::TimeSeries series;
};

// The case in `folder`. Throws InputError naming the folder and the missing or unreadable file.
DrawingCase readDrawingCase(const std::string& folder);

// The run in `folder` and, when it has one, its control (control/), main case first.
std::vector<DrawingCase> readResultFolder(const std::string& folder);

// The index of the output row nearest to `time_s`; InputError if the time is outside the run
// by more than half an output interval.
std::size_t findRow(const sim::TimeSeries& series, double time_s);

// A column's index; InputError naming the file if it is missing.
int findColumn(const sim::TimeSeries& series, const std::string& column, const std::string& file);

}  // namespace atb::draw
