// H cards -> outputs: segment kinematics (centres of gravity, yaw/pitch/roll) and point kinematics
// relative to the vehicle, where the project records what the card asks for.

#include <algorithm>
#include <cstdlib>

#include "deck/conversion_steps.h"

namespace atb::deck {

namespace {

const char* const kPointGroups[3] = {"H.1 point accelerations", "H.2 point velocities",
                                     "H.3 point displacements"};

void addSegmentOutput(const ConversionContext& c, const std::string& segment) {
    std::vector<std::string>& outputs = c.out.experiment.segment_outputs;
    if (std::find(outputs.begin(), outputs.end(), segment) == outputs.end())
        outputs.push_back(segment);
}

// True for KREF = 0 (ATB: the vehicle for H.2, H.3 and H.6) or the vehicle itself.
bool isVehicleReference(const ConversionContext& c, int reference) {
    return reference == 0 || reference == c.deck.getVehicleSegment();
}

// A segment's centre of gravity as a segment output, any other point as a point output named
// <segment>_point<n>; a point asked for twice (H.1 and H.2, say) is recorded once.
void addPointRequest(const ConversionContext& c, const PointRequest& p) {
    const std::string segment = c.getSegmentName(std::abs(p.segment), p.source, "MSG");
    if (p.point == Vector3{}) return addSegmentOutput(c, segment);
    std::vector<PointOutput>& points = c.out.experiment.point_outputs;
    const Vector3 p_S = scale(p.point, c.units.length());
    int onSegment = 0;
    for (const PointOutput& q : points) {
        if (q.segment != segment) continue;
        if (q.p_S_m == p_S) return;
        ++onSegment;
    }
    points.push_back({segment + "_point" + std::to_string(onSegment + 1), segment, p_S});
}

void convertPointRequest(const ConversionContext& c, const PointRequest& p, int group) {
    const std::string topic = kPointGroups[group - 1];
    if (std::abs(p.segment) > c.deck.b.segment_count ||
        (group > 1 && !isVehicleReference(c, p.reference))) {
        c.note(NoteKind::Unsupported, topic,
               "of the vehicle, or relative to a body segment: not recorded; needs outputs "
               "relative to a moving reference",
               p.source);
        return;
    }
    addPointRequest(c, p);
    if (group == 1)
        c.note(NoteKind::Approximated, topic,
               "recorded as the point's (or centre of gravity's) position, velocity and "
               "acceleration relative to the vehicle, in vehicle axes; ATB reports the total "
               "acceleration (minus gravity for MSG < 0) in the segment's axes: needs an "
               "accelerometer output",
               p.source);
    else
        c.note(NoteKind::Exact, topic,
               "relative to the vehicle: outputs.segments for a centre of gravity, outputs.points "
               "otherwise",
               p.source);
}

void convertAngularDisplacements(const ConversionContext& c, const SegmentRequestCard& card) {
    for (const SegmentRequest& q : card.requests) {
        if (!isVehicleReference(c, q.reference) || q.item < 1 || q.item > c.deck.b.segment_count) {
            c.note(NoteKind::Unsupported, "H.6 angular displacements relative to a body segment",
                   "not recorded; needs relative yaw, pitch, roll outputs", card.source);
            continue;
        }
        addSegmentOutput(c, c.getSegmentName(q.item, card.source, "MSG"));
        c.note(NoteKind::Exact, "H.6 angular displacements",
               "yaw, pitch, roll relative to the vehicle (outputs.segments)", card.source);
    }
}

void noteUnsupportedPairs(const ConversionContext& c, const SegmentRequestCard& card,
                          const std::string& what, const std::string& needs) {
    if (!card.requests.empty())
        c.note(NoteKind::Unsupported, what, "not recorded; needs " + needs, card.source);
}

}  // namespace

void convertOutputs(const ConversionContext& c) {
    const HCards& h = c.deck.h;
    for (int group = 1; group <= 3; ++group)
        for (const PointRequest& p : h.points[group - 1]) convertPointRequest(c, p, group);
    noteUnsupportedPairs(c, h.pairs[0], "H.4 segment angular accelerations",
                         "angular acceleration outputs");
    noteUnsupportedPairs(c, h.pairs[1], "H.5 segment angular velocities",
                         "angular velocity outputs");
    convertAngularDisplacements(c, h.pairs[2]);
    if (!h.joint_parameters.empty())
        c.note(NoteKind::Approximated, "H.7 joint parameters",
               "every joint's angles are recorded anyway (joint.<name>.*); ATB's other joint "
               "parameters are not",
               h.joint_parameters_source);
    noteUnsupportedPairs(c, h.pairs[3], "H.8 wind forces", "wind forces");
    noteUnsupportedPairs(c, h.pairs[4], "H.9 joint forces and torques",
                         "joint constraint force and torque outputs");
    for (const PlaneContactCard& k : c.deck.f.plane_contacts)
        if (k.output == 1)
            c.note(NoteKind::Exact, "F.1.b NOUT = 1",
                   "every contact's force and deflection are recorded anyway "
                   "(contact.<plane>.<segment>.*)",
                   k.source);
}

}  // namespace atb::deck
