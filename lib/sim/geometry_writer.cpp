#include "sim/geometry_writer.h"

#include "io/geometry_schema.h"
#include "io/quantity.h"
#include "model/enum_names.h"
#include "sim/model_system.h"

namespace atb::sim {

using io::JsonValue;

namespace {

JsonValue toJson(const Vector3& v) { return JsonValue(JsonValue::Array{v[0], v[1], v[2]}); }

// Ground's two names in the input, "ground" and "vehicle", as one.
std::string nameFrame(const std::string& segment) {
    return segment == "ground" ? kVehicleReference : segment;
}

JsonValue makePoint(const PathPoint& p) {
    const io::GeometryKeys& k = io::getGeometryKeys();
    return JsonValue(
        JsonValue::Object{{k.segment, nameFrame(p.segment)}, {k.point, toJson(p.p_S_m)}});
}

JsonValue makePoints(const std::vector<PathPoint>& points) {
    JsonValue::Array a;
    for (const PathPoint& p : points) a.push_back(makePoint(p));
    return JsonValue(std::move(a));
}

// The ellipsoid's axes are the segment's (model/body.h), so its orientation is the identity.
JsonValue makeSegments(const Experiment& e) {
    const io::GeometryKeys& k = io::getGeometryKeys();
    JsonValue::Array a;
    for (const Segment& s : e.body.segments) {
        const JsonValue ellipsoid(
            JsonValue::Object{{k.semi_axes, toJson(s.contact_ellipsoid.semi_axes_m)},
                              {k.center, toJson(s.contact_ellipsoid.p_S_center_m)},
                              {k.orientation, JsonValue(JsonValue::Array{1.0, 0.0, 0.0, 0.0})}});
        a.emplace_back(JsonValue::Object{
            {k.name, s.name}, {k.description, s.description}, {k.ellipsoid, ellipsoid}});
    }
    return JsonValue(std::move(a));
}

JsonValue makeJoints(const Experiment& e) {
    const io::GeometryKeys& k = io::getGeometryKeys();
    JsonValue::Array a;
    for (const Joint& j : e.body.joints)
        a.emplace_back(JsonValue::Object{{k.name, j.name},
                                         {k.type, getEnumName(getJointTypeNames(), j.type)},
                                         {k.proximal, j.proximal},
                                         {k.distal, j.distal},
                                         {k.center_in_proximal, toJson(j.p_P_J_m)},
                                         {k.center_in_distal, toJson(j.p_D_J_m)}});
    return JsonValue(std::move(a));
}

// A bounded plane's parallelogram corners in order round it: p1, p2, p2 + p3 - p1, p3.
JsonValue makePlanes(const Experiment& e) {
    const io::GeometryKeys& k = io::getGeometryKeys();
    JsonValue::Array a;
    for (const Plane& p : e.environment.planes) {
        const Vector3 p4{p.p2_m[0] + p.p3_m[0] - p.p1_m[0], p.p2_m[1] + p.p3_m[1] - p.p1_m[1],
                         p.p2_m[2] + p.p3_m[2] - p.p1_m[2]};
        JsonValue::Object o{
            {k.name, p.name}, {k.segment, nameFrame(p.segment)}, {k.bounded, p.bounded}};
        if (p.bounded)
            o.emplace_back(k.corners, JsonValue(JsonValue::Array{toJson(p.p1_m), toJson(p.p2_m),
                                                                 toJson(p4), toJson(p.p3_m)}));
        else
            o.emplace_back(k.points, JsonValue(JsonValue::Array{toJson(p.p1_m), toJson(p.p2_m),
                                                                toJson(p.p3_m)}));
        a.emplace_back(std::move(o));
    }
    return JsonValue(std::move(a));
}

JsonValue makeBelts(const Experiment& e) {
    const io::GeometryKeys& k = io::getGeometryKeys();
    JsonValue::Array a;
    for (const Belt& b : e.environment.belts)
        a.emplace_back(JsonValue::Object{{k.name, b.name},
                                         {k.points, makePoints(resolveBeltPoints(b, e.body))}});
    return JsonValue(std::move(a));
}

JsonValue makeMuscles(const Experiment& e) {
    const io::GeometryKeys& k = io::getGeometryKeys();
    JsonValue::Array a;
    for (const MuscleSpec& m : e.musculature.muscles)
        a.emplace_back(JsonValue::Object{{k.id, m.id},
                                         {k.group, m.group},
                                         {k.force_column, "muscle." + m.id + ".force"},
                                         {k.path, makePoints(m.path)}});
    return JsonValue(std::move(a));
}

}  // namespace

JsonValue makeGeometry(const Experiment& e) {
    const io::GeometryKeys& k = io::getGeometryKeys();
    JsonValue::Object units;
    for (io::Dimension d : {io::Dimension::Length, io::Dimension::Force, io::Dimension::Time})
        units.emplace_back(io::getDimensionName(d), io::getSIUnitName(d));
    return JsonValue(JsonValue::Object{
        {k.format, "atb-geometry"},
        {k.version, kGeometryFormatVersion},
        {k.experiment, e.name},
        {k.units, JsonValue(std::move(units))},
        {k.frames,
         "points in the frame of their segment (origin at its centre of mass, x forward, "
         "y right, z down when standing) or of the vehicle (Ground, z down); poses.csv "
         "gives each segment's pose in the vehicle frame"},
        {k.segments, makeSegments(e)},
        {k.joints, makeJoints(e)},
        {k.planes, makePlanes(e)},
        {k.belts, makeBelts(e)},
        {k.muscles, makeMuscles(e)}});
}

}  // namespace atb::sim
