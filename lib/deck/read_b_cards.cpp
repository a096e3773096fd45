// B cards: segments (B.2), joints (B.3), joint springs (B.4), joint damping (B.5) and the
// integration convergence tests (B.6).

#include "deck/card_group_readers.h"

namespace atb::deck {

namespace {

// The ATB V.3 array limit (MODULE_STANDARD MAXSEG = 60, MAXJNT = MAXSEG).
constexpr int kMaxSegments = 60;

void readHeader(ListDirectedReader& in, BCards& b) {
    in.skipComments();
    CardRead r = in.beginCard("B.1");
    b.segment_count = r.readInt("NSEG");
    b.joint_count = r.readInt("NJNT");
    b.body_title = r.readString("BDYTTL");
    b.flexible_bodies = r.readInt("NFBOD");
    b.header_source = r.finish();
    checkRange(b.header_source, "NSEG", b.segment_count, 1, kMaxSegments);
    checkRange(b.header_source, "NJNT", b.joint_count, 0, b.segment_count - 1);
    if (b.flexible_bodies != 0)
        failAtField(b.header_source, b.header_source.first_line, "NFBOD",
                    "deformable bodies (B.1.b cards) are not supported (give 0)");
}

SegmentCard readSegment(ListDirectedReader& in, int number) {
    SegmentCard s;
    CardRead r = in.beginCard("B.2.a", "segment " + std::to_string(number));
    s.name = r.readString("NAME");
    s.weight = r.readReal("WEIGHT");
    s.inertia = r.readVector3("PHI");
    s.semi_axes = r.readVector3("SEMIAX");
    s.centre = r.readVector3("CENTRE");
    s.lpmi = r.readInt("LPMI");
    s.source = r.finish();
    s.source.subject += " " + s.name;
    checkRange(s.source, "LPMI", s.lpmi, 0, 1);
    if (s.lpmi == 1) {
        CardRead axes = in.beginCard("B.2.b", s.source.subject);
        s.principal_ypr = axes.readVector3("YPR");
        s.source.last_line = axes.finish().last_line;
    }
    return s;
}

// B.3.a and B.3.b of joint `number`, whose distal segment is number + 1.
JointCard readJoint(ListDirectedReader& in, int number, int segment_count) {
    JointCard j;
    CardRead a = in.beginCard("B.3.a", "joint " + std::to_string(number));
    j.name = a.readString("JNAME");
    j.proximal = a.readInt("JNT");
    j.type = a.readInt("IPIN");
    j.proximal_location = a.readVector3("PROX_LOC");
    j.distal_location = a.readVector3("DSTL_LOC");
    j.ieuler = a.readInt("IEULER");
    j.tension_max = a.readReal("TENS_MAX");
    j.compression_max = a.readReal("COMP_MAX");
    j.source = a.finish();
    j.source.subject += " " + j.name;
    if (j.proximal < 0)
        failAtField(j.source, j.source.first_line, "JNT",
                    "flexible-element chains (JNT < 0, B.7 cards) are not supported");
    checkRange(j.source, "JNT", j.proximal, 0, segment_count);
    if (j.proximal == number + 1)
        failAtField(j.source, j.source.first_line, "JNT",
                    "a joint cannot join its distal segment to itself");
    if (j.type != 0 && j.type != 1)
        failAtField(j.source, j.source.first_line, "IPIN",
                    std::to_string(j.type) + ": only 0 (ball) and 1 (pin) joints are supported");
    CardRead b = in.beginCard("B.3.b", j.source.subject);
    j.ypr1 = b.readVector3("YPR1");
    j.ypr2 = b.readVector3("YPR2");
    j.ypr3 = b.readVector3("YPR3");
    for (int i = 0; i < 6; ++i) j.axis_order[i] = b.readInt("IDYPR(" + std::to_string(i + 1) + ")");
    j.source.last_line = b.finish().last_line;
    return j;
}

SpringHalf readSpringHalf(CardRead& r, const std::string& which) {
    SpringHalf h;
    h.k1 = r.readReal(which + " K1");
    h.k2 = r.readReal(which + " K2");
    h.k3 = r.readReal(which + " K3");
    h.energy_dissipation = r.readReal(which + " E");
    h.stop = r.readReal(which + " stop");
    return h;
}

JointSpringCard readSpring(ListDirectedReader& in, const JointCard& joint) {
    JointSpringCard s;
    CardRead r = in.beginCard("B.4.a", joint.source.subject);
    s.flexure = readSpringHalf(r, "flexure");
    s.torsion = readSpringHalf(r, "torsion");
    s.source = r.finish();
    return s;
}

JointDampingCard readDamping(ListDirectedReader& in, const JointCard& joint) {
    JointDampingCard d;
    CardRead r = in.beginCard("B.5.a", joint.source.subject);
    d.viscous = r.readReal("C_v");
    d.coulomb = r.readReal("T_c");
    d.coulomb_speed = r.readReal("omega_c");
    d.lock_torque = r.readReal("T_lock");
    d.unlock_torque = r.readReal("T_unlock");
    d.unlock_speed = r.readReal("omega_unlock");
    d.restitution = r.readReal("e");
    d.source = r.finish();
    if (joint.proximal > 0 && !(d.coulomb_speed > 0))
        failAtField(d.source, d.source.first_line, "omega_c",
                    "the speed of full Coulomb friction must be > 0 (ATB stops with error 294)");
    return d;
}

ConvergenceCard readConvergence(ListDirectedReader& in, const SegmentCard& segment) {
    ConvergenceCard c;
    CardRead r = in.beginCard("B.6", segment.source.subject);
    for (int i = 0; i < 12; ++i) c.tests[i] = r.readReal("test(" + std::to_string(i + 1) + ")");
    c.source = r.finish();
    return c;
}

}  // namespace

BCards readBCards(ListDirectedReader& in) {
    BCards b;
    readHeader(in, b);
    for (int i = 1; i <= b.segment_count; ++i) b.segments.push_back(readSegment(in, i));
    in.skipComments();
    for (int j = 1; j <= b.joint_count; ++j) b.joints.push_back(readJoint(in, j, b.segment_count));
    for (const JointCard& j : b.joints) b.springs.push_back(readSpring(in, j));
    for (const JointCard& j : b.joints) b.damping.push_back(readDamping(in, j));
    in.skipComments();
    for (const SegmentCard& s : b.segments) b.convergence.push_back(readConvergence(in, s));
    return b;
}

}  // namespace atb::deck
