// F.8 harness cards -> belts (NF(1) >= 0), and the F.8.d points that belts and muscles share.

#include "deck/conversion_steps.h"
#include "deck/function_registry.h"

namespace atb::deck {

namespace {

// KE must be 0 or KS, and a point on an ellipsoid must not be its centre.
void checkEllipsoidPoint(const ConversionContext& c, const BeltPointCard& p) {
    if (p.ellipsoid == 0) return;
    if (p.ellipsoid != p.segment)
        failAtField(p.source, p.source.first_line, "KE",
                    "a point must ride on its own segment's ellipsoid (KE = KS or 0)");
    const SegmentCard& s = c.deck.b.segments[p.ellipsoid - 1];
    if (!calcPointOnEllipsoid({s.semi_axes, s.centre}, p.point))
        failAtField(p.source, p.source.first_line, "P",
                    "a point on an ellipsoid must not be its centre");
}

// The notes and checks every F.8.d point gets; `sliding` is whether the point's belt slides
// (harness belts do, muscle paths do not).
void noteBeltPoint(const ConversionContext& c, const BeltPointCard& p, bool sliding) {
    if (p.nf[0] != 0 || p.nf[1] != 0 || p.nf[2] != 0 || p.nf[3] != 0)
        c.note(NoteKind::Unsupported, "F.8.d.1 point functions NF1-NF4",
               "not converted (their meaning was not traced)", p.source);
    if (p.nf[4] != 0 && !sliding)
        c.note(NoteKind::Unsupported, "F.8.d.1 NF5 on a muscle point",
               "muscle path points stay fixed on their segments", p.source);
    c.note(NoteKind::Exact, "F.8.d belt and muscle points",
           "reference point P, on an ellipsoid (KE != 0) scaled onto its surface from its centre "
           "(belts: on_ellipsoid), else offset by OFFSET (INPUT_HARNESS, HBPLAY)",
           p.source);
    checkEllipsoidPoint(c, p);
}

// P + OFFSET, or with KE != 0 just P, from the ellipsoid's centre, in SI.
Vector3 getReferencePoint(const ConversionContext& c, const BeltPointCard& p) {
    const Vector3& o = p.ellipsoid != 0 ? Vector3{} : p.offset;
    return scale({p.point[0] + o[0], p.point[1] + o[1], p.point[2] + o[2]}, c.units.length());
}

// The sliding notes of a harness point: NF5 > 0 makes an intermediate point a slip ring.
void noteSliding(const ConversionContext& c, const BeltPointCard& p, bool end) {
    if (p.nf[4] > 0 && end)
        c.note(NoteKind::Approximated, "F.8.d.1 NF5 friction on a belt's end point",
               "dropped: the end points anchor the belt and never slip", p.source);
    if (p.nf[4] > 0 && !end)
        c.note(NoteKind::Approximated, "F.8.d.1 NF5 belt sliding with friction",
               "friction along the belt mu = D4 of NF5 (friction), across it NF5 at 0, D2 for a "
               "constant (lateral_friction), as HBELT limits the two parts of the belt's pull; "
               "once per step the sliding of all points of the belt is solved at once as HPTURB "
               "and HSETC do (up to MAXITR damped linearised steps until the largest is below "
               "EPSDEL): belt material passes through a point while the pull along the belt "
               "exceeds mu times its normal part, and a point on an ellipsoid slides over it "
               "while the pull across exceeds its limit; the gradients by difference quotients, "
               "the step limit relative to the spans; the body feels the pull with both parts "
               "clipped to their limits; points with NF5 = 0 hold the belt fixed (HBELT, HPTURB, "
               "HSETC)",
               p.source);
    if (p.npd != 0 && !end)
        c.note(NoteKind::Unsupported, "F.8.d.1 NPD/DIR sliding direction",
               "not converted: belt material slides along the belt through the point", p.source);
}

// Whether an intermediate point may leave the path (NF5 >= 0, not "kept"): only a point on an
// ellipsoid, whose surface normal the wrap test needs.
bool noteLeavingPath(const ConversionContext& c, const BeltPointCard& p, bool end) {
    if (end) return false;
    if (p.nf[4] < 0) {
        c.note(NoteKind::Exact, "F.8.d.1 NF5 < 0 kept points",
               "the point never leaves the belt path", p.source);
        return false;
    }
    if (p.ellipsoid == 0) {
        c.note(NoteKind::Approximated, "F.8.d.1 points off an ellipsoid (KE = 0)",
               "kept on the belt path: the wrap test needs an ellipsoid's surface", p.source);
        return false;
    }
    c.note(NoteKind::Approximated, "F.8.d.1 points leaving the belt path (NF5 >= 0)",
           "leaves_path [U]: once per step the point is on the path exactly when the belt wraps on "
           "it, n . (u_prev + u_next) < 0 with n its ellipsoid's outward normal and u the unit "
           "vectors to its neighbours on the path; material conserved, a new span takes the F.9 "
           "memory of its most loaded source span; the initial path is the points the belt wraps "
           "on in the initial posture (HBPLAY's test not traced)",
           p.source);
    return true;
}

// A belt point keeps P and rides on_ellipsoid, which the model puts on the body's ellipsoid of
// the segment: the deck's B.2 ellipsoid, so the point is INPUT_HARNESS's adjusted reference.
BeltPoint convertHarnessPoint(const ConversionContext& c, const BeltPointCard& p, bool end,
                              FunctionRegistry& f) {
    noteBeltPoint(c, p, true);
    noteSliding(c, p, end);
    BeltPoint point;
    point.segment = c.getSegmentName(p.segment, p.source, "KS", "vehicle");
    point.p_S_m = getReferencePoint(c, p);
    point.on_ellipsoid = p.ellipsoid != 0;
    point.leaves_path = noteLeavingPath(c, p, end);
    if (p.nf[4] > 0 && !end) {
        point.friction = f.getCoefficient(p.nf[4], 4, p.source, "NF5");
        if (p.ellipsoid != 0)
            point.lateral_friction = f.get(p.nf[4], FunctionUse::BeltFriction, p.source, "NF5");
    }
    return point;
}

}  // namespace

PathPoint convertBeltPoint(const ConversionContext& c, const BeltPointCard& p,
                           const std::string& vehicle) {
    noteBeltPoint(c, p, false);
    PathPoint point{c.getSegmentName(p.segment, p.source, "KS", vehicle), getReferencePoint(c, p)};
    if (p.ellipsoid != 0) {
        const SegmentCard& s = c.deck.b.segments[p.ellipsoid - 1];
        const double L = c.units.length();
        point.p_S_m =
            *calcPointOnEllipsoid({scale(s.semi_axes, L), scale(s.centre, L)}, point.p_S_m);
    }
    return point;
}

namespace {

void convertBelt(const ConversionContext& c, const HarnessBeltCard& b, const std::string& name,
                 FunctionRegistry& f) {
    if (b.nf[0] == 0)
        failAtField(b.source, b.source.first_line, "NF1", "a belt needs a force-strain function");
    Belt belt;
    belt.name = name;
    belt.force = f.get(b.nf[0], FunctionUse::BeltForce, b.source, "NF1");
    belt.slack_m = b.slack * c.units.length();
    belt.unloading = convertUnloading(c, b.nf, b.source, UnloadingArgument::Strain, f);
    // F.8.a: MAXITR = 0 means 10; EPSDEL = 0 means a built-in epsilon, here the model's default.
    if (c.deck.f.max_iterations > 0) belt.max_iterations = c.deck.f.max_iterations;
    if (c.deck.f.belt_tolerance > 0) belt.tolerance_m = c.deck.f.belt_tolerance * c.units.length();
    for (std::size_t k = 0; k < b.points.size(); ++k)
        belt.points.push_back(
            convertHarnessPoint(c, b.points[k], k == 0 || k + 1 == b.points.size(), f));
    c.note(NoteKind::Exact, "F.8.c harness belts",
           "force NF1 against span strain, SLACK shared by span length; the peak of its largest "
           "span tension as the metric <belt>_peak_N",
           b.source);
    c.out.experiment.environment.belts.push_back(belt);
    c.out.provenance.belts.push_back(b.source);
}

}  // namespace

void convertBelts(const ConversionContext& c, FunctionRegistry& f) {
    const FCards& cards = c.deck.f;
    if (!cards.harnesses.empty() && (cards.max_iterations < 0 || cards.belt_tolerance < 0))
        failAtField(cards.harness_source, cards.harness_source.first_line,
                    cards.max_iterations < 0 ? "MAXITR" : "EPSDEL", "must not be negative");
    const std::vector<HarnessCards>& harnesses = cards.harnesses;
    for (std::size_t h = 0; h < harnesses.size(); ++h)
        for (std::size_t k = 0; k < harnesses[h].belts.size(); ++k)
            if (!harnesses[h].belts[k].muscle)
                convertBelt(c, harnesses[h].belts[k],
                            "harness" + std::to_string(h + 1) + "_belt" + std::to_string(k + 1), f);
}

}  // namespace atb::deck
