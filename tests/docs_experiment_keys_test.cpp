// docs/experiment-reference.md names every key of the experiment's field lists (lib/io/*_schema.h):
// a field added to a list and not to the reference fails here.

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "atb_test_paths.h"
#include "io/environment_schema.h"
#include "io/loading_schema.h"
#include "io/metric_schema.h"
#include "io/output_schema.h"
#include "io/posture_schema.h"
#include "io/selection_schema.h"
#include "io/simulation_schema.h"
#include "support/atb_process.h"

namespace atb::io {
namespace {

// A key is named as a word of a `code span` (`key`, `{yaw, pitch}`, `segments.S.yaw`) or as
// `key:` in an example.
bool isDocumented(const std::string& text, const std::string& key) {
    if (text.find(key + ":") != std::string::npos) return true;
    const std::regex word("(^|[^A-Za-z0-9_])" + key + "($|[^A-Za-z0-9_])");
    for (std::size_t open = text.find('`'); open != std::string::npos;) {
        const std::size_t close = text.find('`', open + 1);
        if (close == std::string::npos) return false;
        if (std::regex_search(text.substr(open + 1, close - open - 1), word)) return true;
        open = text.find('`', close + 1);
    }
    return false;
}

void expectDocumented(const std::string& text, const std::vector<std::string>& keys,
                      const std::string& list) {
    for (const std::string& key : keys)
        EXPECT_TRUE(isDocumented(text, key))
            << list << "." << key << " is not in docs/experiment-reference.md";
}

TEST(DocsExperimentKeys, EveryFieldOfTheListsIsInTheReference) {
    const std::string text =
        atb::testing::readFile(std::string(ATB_SOURCE_DIR) + "/docs/experiment-reference.md");
    ASSERT_FALSE(text.empty());
    EXPECT_FALSE(isDocumented(text, "lateral_frictions"));  // a word, not a part of one
    expectDocumented(text, getFieldKeys(getSelectionFields()), "body");
    expectDocumented(text, getFieldKeys(getPostureFields()), "posture");
    expectDocumented(text, getFieldKeys(getOrientationFields()), "posture.segments");
    expectDocumented(text, getFieldKeys(getSeatingFields()), "posture.seat_on");
    expectDocumented(text, getFieldKeys(getLoadingFields()), "loading");
    expectDocumented(text, getFieldKeys(getAddedMassFields()), "loading.added_masses");
    expectDocumented(text, getFieldKeys(getPlaneFields()), "environment.planes");
    expectDocumented(text, getFieldKeys(getPulseDirectionFields()), "environment.pulse");
    expectDocumented(text, getFieldKeys(getPulseFunctionFields()), "environment.pulse");
    expectDocumented(text, getFieldKeys(getContactLawFunctionFields()), "environment.contacts");
    expectDocumented(text, getFieldKeys(getContactLawNumberFields()), "environment.contacts");
    expectDocumented(text, getFieldKeys(getUnloadingFields()), "unloading");
    expectDocumented(text, getFieldKeys(getBeltFunctionFields()), "environment.belts");
    expectDocumented(text, getFieldKeys(getBeltNumberFields()), "environment.belts");
    expectDocumented(text, getFieldKeys(getBeltPointFunctionFields()), "environment.belts.points");
    expectDocumented(text, getFieldKeys(getBeltPointFlagFields()), "environment.belts.points");
    expectDocumented(text, getFieldKeys(getSimulationFields()), "simulation");
    expectDocumented(text, getFieldKeys(getPointOutputFields()), "outputs.points");
    expectDocumented(text, getFieldKeys(getAccelerometerFields()), "outputs.accelerometers");
    expectDocumented(text, getFieldKeys(getSegmentAngleFields()), "outputs.segment_angles");
    expectDocumented(text, getFieldKeys(getAngularOutputFields()), "outputs.angular");
    expectDocumented(text, getFieldKeys(getJointLoadOutputFields()), "outputs.joint_loads");
    expectDocumented(text, getFieldKeys(getSumFields()), "outputs.sums");
    expectDocumented(text, getFieldKeys(getMetricFields()), "metrics");
    expectDocumented(text, {getConditionFields().quantity_key}, "metrics.when");
}

}  // namespace
}  // namespace atb::io
