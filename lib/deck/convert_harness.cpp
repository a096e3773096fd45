// F.8 harness cards -> belts (NF(1) >= 0), and the F.8.d points that belts and muscles share.

#include <cmath>

#include "deck/conversion_steps.h"
#include "deck/function_registry.h"

namespace atb::deck {

namespace {

// The adjusted reference of INPUT_HARNESS: on an ellipsoid (KE != 0) P is scaled onto its surface
// and offset by its centre; otherwise the point is P + OFFSET.
Vector3 getBeltPoint(const ConversionContext& c, const BeltPointCard& p) {
    Vector3 offset = p.offset, point = p.point;
    if (p.ellipsoid != 0) {
        if (p.ellipsoid != p.segment)
            failAtField(p.source, p.source.first_line, "KE",
                        "a point must ride on its own segment's ellipsoid (KE = KS or 0)");
        const SegmentCard& s = c.deck.b.segments[p.ellipsoid - 1];
        double q = 0;
        for (int i = 0; i < 3; ++i) q += std::pow(p.point[i] / s.semi_axes[i], 2);
        if (!(q > 0))
            failAtField(p.source, p.source.first_line, "P",
                        "a point on an ellipsoid must not be its centre");
        point = scale(p.point, 1 / std::sqrt(q));
        offset = s.centre;
    }
    return scale({point[0] + offset[0], point[1] + offset[1], point[2] + offset[2]},
                 c.units.length());
}

}  // namespace

PathPoint convertBeltPoint(const ConversionContext& c, const BeltPointCard& p,
                           const std::string& vehicle) {
    if (p.nf[4] != 0 || p.nf[0] != 0 || p.nf[1] != 0 || p.nf[2] != 0 || p.nf[3] != 0)
        c.note(NoteKind::Unsupported,
               "F.8.d.1 belt sliding (NF5 friction, NF5 < 0 kept points, NPD/DIR)",
               "points stay fixed on their segments; needs belt sliding with friction and the "
               "dropping of points where the belt stops wrapping (HBPLAY, HPTURB)",
               p.source);
    c.note(NoteKind::Exact, "F.8.d belt and muscle points",
           "reference point P, on an ellipsoid scaled onto its surface and offset by its centre, "
           "else offset by OFFSET (INPUT_HARNESS, HBPLAY)",
           p.source);
    return {c.getSegmentName(p.segment, p.source, "KS", vehicle), getBeltPoint(c, p)};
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
    for (const BeltPointCard& p : b.points)
        belt.points.push_back(convertBeltPoint(c, p, "vehicle"));
    c.note(NoteKind::Exact, "F.8.c harness belts",
           "force NF1 against span strain, SLACK shared by span length; the peak of its largest "
           "span tension as the metric <belt>_peak_N",
           b.source);
    if (b.nf[1] > 0 || b.nf[2] > 0 || b.nf[3] > 0)
        c.note(NoteKind::Unsupported, "F.8.c NF2/NF3/NF4 (inertial spike, R and G factors)",
               "left out: the belt is elastic, unloading follows loading; needs the F.9 R/G "
               "unloading rule",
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
