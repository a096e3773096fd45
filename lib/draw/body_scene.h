#pragma once
// The body of one case at one output time in the vehicle frame (Ground), from its geometry and
// poses: the ellipsoids, the planes as polygons, the belt spans and the muscle paths with their
// forces.

#include <string>
#include <vector>

#include "draw/drawing_case.h"

namespace atb::draw {

struct SceneEllipsoid {
    std::string segment;
    SimTK::Vec3 p_G_center{0};
    SimTK::Rotation R_GE;
    SimTK::Vec3 semi_axes{0};
};

struct ScenePolygon {
    std::string name;
    std::vector<SimTK::Vec3> corners_G;
};

// A polyline carrying one force: a muscle's whole path, or one span of a belt.
struct SceneLine {
    std::string name;
    std::vector<SimTK::Vec3> points_G;
    double force_N = 0;
};

struct BodyScene {
    double time_s = 0;
    std::vector<SceneEllipsoid> ellipsoids;
    std::vector<ScenePolygon> planes;
    std::vector<SceneLine> belt_spans;
    std::vector<SceneLine> muscles;
};

// An unbounded plane is drawn as the square of this half-width round its first point.
inline constexpr double kUnboundedPlaneHalfWidth_m = 1.0;

// The scene at output row `row`. Throws InputError for a pose or force column that is missing.
BodyScene makeBodyScene(const DrawingCase& c, std::size_t row);

}  // namespace atb::draw
