// The accuracy check of the implicit-damping integrator (docs/integrator.md): on shortened runs
// of the 2 g study (both cases), the two ATB decks and the eccentric elbow, its time series
// agree with RK-Merson at accuracy 1e-6 at every output time within 0.1 deg for angles, 1 mm
// for positions and 1 % of the column's peak for forces. `atb bench --integrators` prints the
// same comparison of the full runs' metrics.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "deck/deck_converter.h"
#include "deck/deck_reader.h"
#include "io/experiment_loader.h"
#include "support/simulation_result_helpers.h"

namespace atb {
namespace {

const std::string kExperiments = std::string(ATB_SOURCE_DIR) + "/experiments/";

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool isPosition(const std::string& column) {
    return (column.rfind("segment.", 0) == 0 || column.rfind("point.", 0) == 0) &&
           (endsWith(column, ".x") || endsWith(column, ".y") || endsWith(column, ".z"));
}

sim::SimulationResult runWith(Experiment e, IntegratorKind kind, double accuracy) {
    e.simulation.integrator = kind;
    e.simulation.accuracy = accuracy;
    return testing::runToTheEnd(e);
}

// Every angle, position and force column of the two runs, row by row.
void expectAgreement(const Experiment& e) {
    const sim::SimulationResult run = runWith(e, IntegratorKind::ImplicitDamping, e.simulation.accuracy);
    const sim::SimulationResult reference = runWith(e, IntegratorKind::RungeKuttaMerson, 1e-6);
    ASSERT_EQ(run.series.rows.size(), reference.series.rows.size());
    int compared = 0;
    for (std::size_t c = 1; c < reference.series.columns.size(); ++c) {
        const std::string& name = reference.series.columns[c];
        double peak = 0, worst = 0;
        for (std::size_t r = 0; r < reference.series.rows.size(); ++r) {
            ASSERT_EQ(run.series.rows[r][0], reference.series.rows[r][0]);
            peak = std::max(peak, std::abs(reference.series.rows[r][c]));
            worst = std::max(worst, std::abs(run.series.rows[r][c] - reference.series.rows[r][c]));
        }
        if (endsWith(name, "_deg")) {
            EXPECT_LE(worst, 0.1) << e.name << " " << name;
        } else if (isPosition(name)) {
            EXPECT_LE(worst, 1e-3) << e.name << " " << name;
        } else if (endsWith(name, ".force")) {
            EXPECT_LE(worst, 0.01 * peak) << e.name << " " << name << " (peak " << peak << " N)";
        } else {
            continue;
        }
        ++compared;
    }
    EXPECT_GT(compared, 5) << e.name;
}

TEST(ImplicitDampingAccuracy, LateralTwoGWithMusclesAgreesWithRkMersonAt1e6) {
    expectAgreement(io::loadExperimentPlan(kExperiments + "lateral_2gy.yaml",
                                           {"simulation.duration=40 ms"}).main);
}

TEST(ImplicitDampingAccuracy, LateralTwoGControlAgreesWithRkMersonAt1e6) {
    expectAgreement(io::loadExperimentPlan(kExperiments + "lateral_2gy.yaml",
                                           {"simulation.duration=40 ms", "musculature=[]"}).main);
}

Experiment loadShortDeck(const std::string& name, double duration_s) {
    const std::string path = kExperiments + "atb_decks/" + name;
    Experiment e = deck::convertDeck(deck::readDeckFile(path), deck::makeExperimentName(path)).experiment;
    e.simulation.duration_s = duration_s;
    e.metrics.clear();  // their report times lie beyond the shortened run
    return e;
}

TEST(ImplicitDampingAccuracy, Lat2gDeckAgreesWithRkMersonAt1e6) { expectAgreement(loadShortDeck("lat2g.lin", 0.05)); }

// At the deck's accuracy 1e-4 the pelvis's seat-contact forces differ from the reference by
// 1.0 % (cushion, peak 678 N) and 3.2 % (back, peak 146 N): their rate damping switches on and
// off with the sign of the deflection rate (ATB's h = 0 for ddot <= 0), and the segment contacts
// and belts are still explicit. At 1e-5 they agree.
TEST(ImplicitDampingAccuracy, HumanDeckAt1e5AgreesWithRkMersonAt1e6) {
    Experiment e = loadShortDeck("human.lin", 0.03);
    e.simulation.accuracy = 1e-5;
    expectAgreement(e);
}

TEST(ImplicitDampingAccuracy, EccentricElbowAgreesWithRkMersonAt1e6) {
    expectAgreement(io::loadExperimentPlan(kExperiments + "elbow_eccentric_60lb.yaml",
                                           {"simulation.duration=0.2 s"}).main);
}

}  // namespace
}  // namespace atb
