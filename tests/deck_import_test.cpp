// atb import-deck: a converted deck written as YAML (lib/deck/deck_yaml_writer.h) loads back
// through io::loadExperiment to the same Experiment, builds and runs; the command line works; and
// the muscle fixture gives the same muscle forces as the equivalent experiment using
// muscles/neck.yaml.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "deck/deck_converter.h"
#include "deck/deck_reader.h"
#include "deck/deck_yaml_writer.h"
#include "io/experiment_loader.h"
#include "sim/model_system.h"
#include "sim/simulation.h"
#include "support/deck_experiment_comparison.h"
#include "support/temp_folder.h"

namespace atb::deck {
namespace {

const std::string kSource = ATB_SOURCE_DIR;
const std::string kFixtures = kSource + "/tests/fixtures/decks/";
const std::string kSharedDecks = kSource + "/experiments/atb_decks/";

using atb::testing::TempFolder;

DeckConversion convertFile(const std::string& path) {
    return convertDeck(readDeckFile(path), makeExperimentName(path));
}

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

class DeckImportRoundTrip : public ::testing::TestWithParam<std::string> {};

// Verify the written YAML loads back to the converted Experiment, field by field.
TEST_P(DeckImportRoundTrip, YamlLoadsBackToTheSameExperiment) {
    const DeckConversion c = convertFile(GetParam());
    const TempFolder folder;
    const std::string yaml = folder.write(c.experiment.name + ".yaml", writeDeckExperimentYaml(c));
    const Experiment loaded = io::loadExperimentFile(yaml);
    atb::testing::ExperimentComparison().expectEqual(c.experiment, loaded);
}

INSTANTIATE_TEST_SUITE_P(Decks, DeckImportRoundTrip,
                         ::testing::Values(kSharedDecks + "lat2g.lin", kSharedDecks + "human.lin",
                                           kFixtures + "lat2g_muscles.lin",
                                           kFixtures + "two_segments_si.lin"));

// Verify the YAML's header lists the three kinds of notes and items carry their deck cards.
TEST(DeckImport, YamlCarriesTheReportAndCardComments) {
    const std::string yaml = writeDeckExperimentYaml(convertFile(kSharedDecks + "lat2g.lin"));
    for (const char* part : {"# Converted exactly:", "# Approximated (how):",
                             "# Not converted (the physics it needs):", "E.7 joint function",
                             "flexure_function:",
                             "- name: LT  # B.2.a lines 8-9",
                             "- name: RH  # B.3.a lines 46-47, B.4.a line 70, B.5.a line 84",
                             "simulation:  # A.4 line 5", "# F.1.b line 311", "# F.3.b line 325",
                             "# G.3.a line 369"})
        EXPECT_NE(yaml.find(part), std::string::npos) << part;
}

// Both shared decks run to their end with finite outputs, with their E.7 joint functions and
// segment-segment contacts (and without the belt unloading the report lists).
TEST(DeckImport, BothDecksRunToTheEnd) {
    for (const std::string deck : {"lat2g.lin", "human.lin"}) {
        const Experiment e = convertFile(kSharedDecks + deck).experiment;
        const sim::SimulationResult r = sim::runSimulation(sim::ModelSystem(e));
        ASSERT_TRUE(r.completed) << deck << ": " << r.error;
        EXPECT_NEAR(r.series.rows.back()[0], e.simulation.duration_s, 1e-9) << deck;
        EXPECT_GE(r.series.findColumn("energy.kinetic"), 0) << deck;
        for (const std::vector<double>& row : r.series.rows)
            for (std::size_t k = 0; k < row.size(); ++k)
                ASSERT_TRUE(std::isfinite(row[k]))
                        << deck << " column " << k << " at t = " << row[0];
        if (deck != "human.lin") continue;
        const int feet = r.series.findColumn("segment_contact.LF.RF.force");
        ASSERT_GE(feet, 0);
        double peak = 0;
        for (const std::vector<double>& row : r.series.rows) peak = std::max(peak, row[feet]);
        EXPECT_GT(peak, 100) << "the feet press together in the frontal sled run (about 300 N)";
    }
}

// Verify the muscle cards give the same forces as the same muscles taken from muscles/neck.yaml
// in the same experiment, to round-off.
TEST(DeckImport, MuscleDeckGivesTheForcesOfTheMuscleFile) {
    const DeckConversion c = convertFile(kFixtures + "lat2g_muscles.lin");
    const TempFolder folder;
    const std::string yaml = folder.write("muscles.yaml", writeDeckExperimentYaml(c));
    const std::string overrides[] = {
            "simulation.duration=0.1 s",
            "musculature=[{file: " + kSource +
                    "/muscles/neck.yaml, side: right, include: "
                    "[longus_capitis_r, sternocleidomastoideus_r, scalenus_r]}]"};
    const Experiment deck = io::loadExperimentFile(yaml, {overrides[0]});
    const Experiment file = io::loadExperimentFile(yaml, {overrides[0], overrides[1]});
    const sim::SimulationResult a = sim::runSimulation(sim::ModelSystem(deck));
    const sim::SimulationResult b = sim::runSimulation(sim::ModelSystem(file));
    ASSERT_TRUE(a.completed && b.completed) << a.error << b.error;
    const std::pair<const char*, const char*> pairs[] = {
            {"muscle2_r", "longus_capitis_r"},
            {"muscle3_section1_r", "sternocleidomastoideus_r"},
            {"muscle3_section2_r", "scalenus_r"}};
    ASSERT_EQ(a.series.rows.size(), b.series.rows.size());
    for (const auto& [deckId, fileId] : pairs) {
        const int ka = a.series.findColumn("muscle." + std::string(deckId) + ".force");
        const int kb = b.series.findColumn("muscle." + std::string(fileId) + ".force");
        ASSERT_GE(ka, 0);
        ASSERT_GE(kb, 0);
        double peak = 0;
        for (std::size_t i = 0; i < a.series.rows.size(); ++i) {
            EXPECT_NEAR(a.series.rows[i][ka], b.series.rows[i][kb],
                        1e-9 * (1 + std::abs(b.series.rows[i][kb])))
                    << deckId << " at row " << i;
            peak = std::max(peak, a.series.rows[i][ka]);
        }
        EXPECT_GT(peak, 1.0) << deckId << " must develop force for the check to mean anything";
    }
}

int runAtb(const std::string& arguments, const std::string& output) {
    const int status = std::system(
            (std::string(ATB_EXECUTABLE) + " " + arguments + " > " + output + " 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Verify `atb import-deck DECK -o DIR` writes DIR/<name>.yaml that `atb run` accepts, and a bad
// deck exits 2 with the file, line, card and field.
TEST(DeckImport, CommandLine) {
    const TempFolder folder;
    const std::string log = folder.path("log.txt");
    ASSERT_EQ(runAtb("import-deck " + kSharedDecks + "lat2g.lin -o " + folder.path("out"), log), 0)
            << readText(log);
    EXPECT_NE(readText(log).find("wrote " + folder.path("out/lat2g.yaml")), std::string::npos)
            << readText(log);
    EXPECT_TRUE(std::filesystem::exists(folder.path("out/lat2g.yaml")));
    EXPECT_EQ(runAtb("run " + folder.path("out/lat2g.yaml") + " -o " + folder.path("results") +
                             " --set simulation.duration='0.01 s'",
                     log),
              0)
            << readText(log);
    std::string bad = readText(kSharedDecks + "lat2g.lin");
    bad.replace(bad.find("     15     14"), 14, "     15.0   14");
    const std::string badDeck = folder.write("bad.lin", bad);
    EXPECT_EQ(runAtb("import-deck " + badDeck + " -o " + folder.path("out"), log), 2);
    EXPECT_NE(readText(log).find(
                      "bad.lin:7: card B.1, field NSEG: an integer field takes no decimal point"),
              std::string::npos)
            << readText(log);
    EXPECT_EQ(runAtb("import-deck --help", log), 0);
    EXPECT_EQ(runAtb("import-deck", log), 2);
}

}  // namespace
}  // namespace atb::deck
