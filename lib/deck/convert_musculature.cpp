// F.8 cards with NF(1) < 0 -> MuscleSpecs: Freivalds's active muscles (report Appendix D), one
// per belt ("section") of a harness ("muscle"), as his HINPUT prints them.

#include <cmath>

#include "body/posture.h"
#include "deck/conversion_steps.h"

namespace atb::deck {

namespace {

// The straight-span length of the path in the converted posture (model_system's rest length).
double calcInitialPathLength(const ConversionContext& c, const std::vector<PathPoint>& path) {
    const Experiment& e = c.out.experiment;
    const auto poses = body::calcSegmentPoses(e.body, e.posture, e.selection.base);
    const auto inGround = [&](const PathPoint& p) {
        const SimTK::Vec3 v(p.p_S_m[0], p.p_S_m[1], p.p_S_m[2]);
        return p.segment == "ground" ? v : poses.at(p.segment) * v;
    };
    double length = 0;
    for (std::size_t i = 1; i < path.size(); ++i)
        length += (inGround(path[i]) - inGround(path[i - 1])).norm();
    return length;
}

// The right side for points at y >= 0 on average (ATB's y points to the body's right).
std::string getSide(const std::vector<PathPoint>& path) {
    double y = 0;
    for (const PathPoint& p : path) y += p.p_S_m[1];
    return y >= 0 ? "r" : "l";
}

MuscleSpec convertMuscle(const ConversionContext& c, const HarnessBeltCard& b, int harness,
                         int belt, bool sections) {
    const MuscleCard& card = *b.muscle;
    MuscleSpec m;
    m.muscle = "muscle" + std::to_string(harness);
    if (sections) m.section = "section" + std::to_string(belt);
    m.region = "deck_f8";
    for (const BeltPointCard& p : b.points) m.path.push_back(convertBeltPoint(c, p, "ground"));
    m.side = getSide(m.path);
    m.id = m.muscle + (m.section.empty() ? "" : "_" + m.section) + "_" + m.side;
    m.fscale_N = card.fscale * c.units.force();
    m.motor_units = {card.ftyp1_percent, card.fmu_percent, card.rectim * c.units.time(),
                     card.del * c.units.time()};
    c.note(NoteKind::Exact, "F.8.c active muscles (NF(1) < 0)",
           "FSCALE, FTYP1, FMU, RECTIM, DEL (Appendix D) on the F.8.d points as origin, via "
           "points and insertion; HINPUT's input rules apply at run time",
           b.source);
    if (b.slack != 0) {
        m.rest_length_m = calcInitialPathLength(c, m.path) + b.slack * c.units.length();
        c.note(NoteKind::Approximated, "F.8.c XLONG of a muscle",
               "rest length = initial path length + XLONG, as for a belt's reference length "
               "(Appendix D: 'the slack is not needed')",
               b.source);
    }
    return m;
}

}  // namespace

void convertMusculature(const ConversionContext& c) {
    const std::vector<HarnessCards>& harnesses = c.deck.f.harnesses;
    for (std::size_t h = 0; h < harnesses.size(); ++h) {
        const std::vector<HarnessBeltCard>& belts = harnesses[h].belts;
        for (std::size_t k = 0; k < belts.size(); ++k) {
            if (!belts[k].muscle) continue;
            MuscleSpec m = convertMuscle(c, belts[k], static_cast<int>(h) + 1,
                                         static_cast<int>(k) + 1, belts.size() > 1);
            c.out.experiment.musculature.muscles.push_back(m);
            c.out.provenance.muscles.push_back(belts[k].source);
        }
    }
}

}  // namespace atb::deck
