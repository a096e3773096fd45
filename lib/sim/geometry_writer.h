#pragma once
// What a run keeps for drawing, once (geometry.json, docs/drawing.md): the segments' contact
// ellipsoids, the joint centres, the planes, the belt points and the muscle path points, each in
// the frame of the segment that carries it ("vehicle" for Ground), SI units. With poses.csv
// (sim/pose_sampler.h) it places everything in the vehicle frame at every output time.

#include "io/json_writer.h"
#include "model/experiment.h"

namespace atb::sim {

inline constexpr int kGeometryFormatVersion = 1;

io::JsonValue makeGeometry(const Experiment& experiment);

}  // namespace atb::sim
