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

// The notes and checks every F.8.d point gets.
void noteBeltPoint(const ConversionContext& c, const BeltPointCard& p) {
    if (p.nf[4] != 0 || p.nf[0] != 0 || p.nf[1] != 0 || p.nf[2] != 0 || p.nf[3] != 0)
        c.note(NoteKind::Unsupported,
               "F.8.d.1 belt sliding (NF5 friction, NF5 < 0 kept points, NPD/DIR)",
               "points stay fixed on their segments; needs belt sliding with friction and the "
               "dropping of points where the belt stops wrapping (HBPLAY, HPTURB)",
               p.source);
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

// A belt point keeps P and rides on_ellipsoid, which the model puts on the body's ellipsoid of
// the segment: the deck's B.2 ellipsoid, so the point is INPUT_HARNESS's adjusted reference.
BeltPoint convertHarnessPoint(const ConversionContext& c, const BeltPointCard& p) {
    noteBeltPoint(c, p);
    BeltPoint point;
    point.segment = c.getSegmentName(p.segment, p.source, "KS", "vehicle");
    point.p_S_m = getReferencePoint(c, p);
    point.on_ellipsoid = p.ellipsoid != 0;
    return point;
}

}  // namespace

PathPoint convertBeltPoint(const ConversionContext& c, const BeltPointCard& p,
                           const std::string& vehicle) {
    noteBeltPoint(c, p);
    PathPoint point{c.getSegmentName(p.segment, p.source, "KS", vehicle), getReferencePoint(c, p)};
    if (p.ellipsoid != 0) {
        const SegmentCard& s = c.deck.b.segments[p.ellipsoid - 1];
        const double L = c.units.length();
        point.p_S_m = *calcPointOnEllipsoid({scale(s.semi_axes, L), scale(s.centre, L)}, point.p_S_m);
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
    for (const BeltPointCard& p : b.points) belt.points.push_back(convertHarnessPoint(c, p));
    c.note(NoteKind::Exact, "F.8.c harness belts",
           "force NF1 against span strain, SLACK shared by span length; the peak of its largest "
           "span tension as the metric <belt>_peak_N",
           b.source);
    c.out.experiment.environment.belts.push_back(belt);
    c.out.provenance.belts.push_back(b.source);
}

}  // namespace

void convertBelts(const ConversionContext& c, FunctionRegistry& f) {
    const std::vector<HarnessCards>& harnesses = c.deck.f.harnesses;
    for (std::size_t h = 0; h < harnesses.size(); ++h)
        for (std::size_t k = 0; k < harnesses[h].belts.size(); ++k)
            if (!harnesses[h].belts[k].muscle)
                convertBelt(c, harnesses[h].belts[k],
                            "harness" + std::to_string(h + 1) + "_belt" + std::to_string(k + 1), f);
}

}  // namespace atb::deck
