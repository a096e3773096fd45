// human.lin against the original ATB V.3 solver's output (experiments/atb_decks/
// human_lin_atb_v3.csv, its provenance and caveat in experiments/atb_decks/README.md): the
// headline peaks and their times over the first 170 ms, which hold every peak of the table
// (docs/validation-human-lin.md explains each difference). Peaks that meet the target (within
// 10 %) are held there; every difference, met or not, is held at its documented size so that a
// change to the belt, contact or output code that moves it shows here.

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "compare/comparison_files.h"
#include "compare/run_curves.h"
#include "deck/deck_converter.h"
#include "deck/deck_reader.h"
#include "io/reference_loader.h"
#include "support/simulation_result_helpers.h"

namespace atb {
namespace {

const std::string kDecks = std::string(ATB_SOURCE_DIR) + "/experiments/atb_decks/";
constexpr double kWindow_s = 0.17;
constexpr double kLbf_N = 4.4482216152605;

// The reference table: column name -> values, one per row, and the times in s.
struct Table {
    std::vector<double> time_s;
    std::map<std::string, std::vector<double>> columns;
};

Table readReference() {
    std::ifstream in(kDecks + "human_lin_atb_v3.csv");
    EXPECT_TRUE(in) << "the reference table is missing";
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');) names.push_back(name);
    Table t;
    while (std::getline(in, line)) {
        std::stringstream row(line);
        std::string cell;
        for (std::size_t k = 0; std::getline(row, cell, ','); ++k) {
            const double v = std::stod(cell);
            if (k == 0)
                t.time_s.push_back(v / 1000);
            else
                t.columns[names.at(k)].push_back(v);
        }
    }
    return t;
}

struct Peak {
    double value = 0;
    double time_s = 0;
};

// The largest |value| at the table's times up to the window's end; `values` at those times.
Peak findPeak(const std::vector<double>& time_s, const std::vector<double>& values) {
    Peak p;
    for (std::size_t r = 0; r < time_s.size() && time_s[r] <= kWindow_s + 1e-9; ++r)
        if (std::abs(values[r]) > std::abs(p.value)) p = {values[r], time_s[r]};
    return p;
}

// The run's column at the table's times (both print every 2 ms).
std::vector<double> sampleRun(const sim::SimulationResult& run, const std::vector<double>& time_s,
                              const std::string& column, double scale) {
    const int c = run.series.findColumn(column);
    EXPECT_GE(c, 0) << column;
    std::vector<double> values;
    std::size_t r = 0;
    for (double t : time_s) {
        while (r < run.series.rows.size() && run.series.rows[r][0] < t - 1e-9) ++r;
        if (r == run.series.rows.size() || c < 0) break;
        EXPECT_NEAR(run.series.rows[r][0], t, 1e-9) << "the run prints at other times";
        values.push_back(run.series.rows[r][c] / scale);
    }
    return values;
}

// One headline quantity: the run's peak relative to the table's, (run - ATB) / ATB, and its time
// relative to the table's, as docs/validation-human-lin.md gives them.
struct Headline {
    std::string run_column;
    std::string table_column;
    double scale;     // run units per table unit
    double relative;  // documented (run - ATB) / ATB
    double time_ms;   // documented run - ATB time of peak
};

const std::vector<Headline> kHeadlines = {
    {"accel.H.resultant_g", "H_acc_res_g", 1, -0.082, 20},
    {"accel.UT.resultant_g", "UT_acc_res_g", 1, 0.006, -8},
    {"belt.harness1_belt1.first_force", "lap_end1_lb", kLbf_N, 0.380, -2},
    {"belt.harness1_belt1.last_force", "lap_end2_lb", kLbf_N, 0.347, -2},
    {"belt.harness1_belt2.first_force", "lshoulder_end1_lb", kLbf_N, -0.027, 2},
    {"belt.harness1_belt2.last_force", "lshoulder_end2_lb", kLbf_N, -0.130, -20},
    {"belt.harness1_belt3.first_force", "rshoulder_end1_lb", kLbf_N, -0.030, 2},
    {"belt.harness1_belt3.last_force", "rshoulder_end2_lb", kLbf_N, -0.149, -14},
    {"belt.harness1_belt4.first_force", "neg_g_end1_lb", kLbf_N, 0.004, -4},
};

TEST(HumanLinReference, HeadlinePeaksStayAtTheirDocumentedDifferenceFromAtb) {
    const Table table = readReference();
    ASSERT_EQ(table.time_s.size(), 151u);
    const std::string path = kDecks + "human.lin";
    Experiment e =
        deck::convertDeck(deck::readDeckFile(path), deck::makeExperimentName(path)).experiment;
    e.simulation.duration_s = kWindow_s;
    e.metrics.clear();  // their report times lie beyond the shortened run
    const sim::SimulationResult run = testing::runToTheEnd(e);
    for (const Headline& h : kHeadlines) {
        const Peak atb = findPeak(table.time_s, table.columns.at(h.table_column));
        const Peak ours =
            findPeak(table.time_s, sampleRun(run, table.time_s, h.run_column, h.scale));
        const double relative = (std::abs(ours.value) - std::abs(atb.value)) / std::abs(atb.value);
        const double dt_ms = 1000 * (ours.time_s - atb.time_s);
        // Held at the documented size (the belt forces move by a few per cent with the
        // integrator's step sequence: their F.9 memories and slip update once per step).
        EXPECT_NEAR(relative, h.relative, 0.05) << h.table_column << ": peak " << ours.value;
        EXPECT_NEAR(dt_ms, h.time_ms, 4.01) << h.table_column << ": at " << 1000 * ours.time_s;
        if (std::abs(h.relative) <= 0.10) EXPECT_LE(std::abs(relative), 0.10) << h.table_column;
        if (std::abs(h.time_ms) <= 5) EXPECT_LE(std::abs(dt_ms), 5.01) << h.table_column;
    }
}

// Both start from the same belt pretension: the SLACK pre-stretch shared by span length (card
// F.8.c) gives the table's first row exactly (the shoulder straps' first spans are left out: their
// top points slide towards the neck in the first step, docs/validation-human-lin.md).
TEST(HumanLinReference, InitialBeltTensionsAreAtbsFirstRow) {
    const Table table = readReference();
    const std::string path = kDecks + "human.lin";
    Experiment e =
        deck::convertDeck(deck::readDeckFile(path), deck::makeExperimentName(path)).experiment;
    e.simulation.duration_s = 0.022;  // the shortest run the helper accepts (11 rows)
    e.metrics.clear();
    const sim::SimulationResult run = testing::runToTheEnd(e);
    EXPECT_NEAR(testing::getValue(run, 0, "belt.harness1_belt1.first_force") / kLbf_N,
                table.columns.at("lap_end1_lb")[0], 0.01);
    EXPECT_NEAR(testing::getValue(run, 0, "belt.harness1_belt4.first_force") / kLbf_N,
                table.columns.at("neg_g_end1_lb")[0], 0.01);
    EXPECT_NEAR(testing::getValue(run, 0, "belt.harness1_belt2.last_force") / kLbf_N,
                table.columns.at("lshoulder_end2_lb")[0], 0.01);
}

// The ISO/TS 18571 rating over the whole 300 ms (experiments/atb_decks/human_lin_atb_v3.yaml
// pairs the columns, as `atb compare` reads it): the head and upper-torso resultants and the lap
// and shoulder belt ends rate at least 0.8 (docs/comparing.md gives 0.83-0.98). The negative-g
// strap does not: the project's strap takes up to 185 N in the rebound after 250 ms where the
// table stays below 3 lbf (docs/validation-human-lin.md); its rating is held below 0.8 so that a
// change which brings the rebound nearer the table shows here.
TEST(HumanLinReference, RatingsAgainstAtbOverTheWholeRun) {
    const std::string path = kDecks + "human.lin";
    Experiment e =
        deck::convertDeck(deck::readDeckFile(path), deck::makeExperimentName(path)).experiment;
    const sim::SimulationResult run = testing::runToTheEnd(e);
    const compare::ReferenceSpec spec =
        io::parseReference(io::YamlNode::loadFile(kDecks + "human_lin_atb_v3.yaml"));
    const compare::ReferenceComparison c =
        compare::compareWithSpec(compare::makeRunCurves(run.series, path), spec);
    std::map<std::string, double> rating;
    for (const compare::CurveComparison& curve : c.curves)
        rating[curve.pairing.reference_column] = curve.rating.overall;
    for (const char* column :
         {"H_acc_res_g", "UT_acc_res_g", "lap_end1_lb", "lap_end2_lb", "lshoulder_end1_lb",
          "lshoulder_end2_lb", "rshoulder_end1_lb", "rshoulder_end2_lb"})
        EXPECT_GE(rating.at(column), 0.8) << column;
    // Since the slip of every belt point is solved at once (env/harness_slip_solve.h) the
    // resultants rate above 0.9 and the shoulder straps' anchor ends above 0.95.
    for (const char* column : {"H_acc_res_g", "UT_acc_res_g"})
        EXPECT_GE(rating.at(column), 0.9) << column;
    for (const char* column : {"lshoulder_end1_lb", "rshoulder_end1_lb"})
        EXPECT_GE(rating.at(column), 0.95) << column;
    EXPECT_LT(rating.at("neg_g_end1_lb"), 0.8);
    EXPECT_LT(rating.at("neg_g_end2_lb"), 0.8);
}

}  // namespace
}  // namespace atb
