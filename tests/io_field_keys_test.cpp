// lib/io/field_keys.h's lookup of a key by the member its field holds (the loaders' checks across
// fields name keys this way), and a function field's access to its member: a required function
// is always there, an optional one only once set.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "io/environment_schema.h"
#include "io/metric_schema.h"
#include "io/muscle_schema.h"

namespace atb::io {
namespace {

// Verify each member gives its own field's key, not the list's first, across the kinds of
// members the lists hold: plain member pointers, variants, and two members of one type.
TEST(FieldKeys, MemberKeyIsTheKeyOfTheFieldThatHoldsIt) {
    EXPECT_EQ(getMemberKey(getContactLawFunctionFields(), &ContactLaw::rate_factor), "rate_factor");
    EXPECT_EQ(getMemberKey(getContactLawFunctionFields(), &ContactLaw::friction), "friction");
    EXPECT_EQ(getMemberKey(getUnloadingFields(), &Unloading::permanent_set), "permanent_set");
    EXPECT_EQ(getMemberKey(getBeltPointFlagFields(), &BeltPoint::leaves_path), "leaves_path");
    EXPECT_EQ(getMemberKey(getPlaneFields(), &Plane::bounded), "bounded");
    EXPECT_EQ(getMemberKey(getMuscleLabelFields(), &MuscleSpec::group), "group");
    EXPECT_EQ(getMemberKey(getMetricFields(), &MetricSpec::time_s), "at");
    EXPECT_EQ(getMemberKey(getMetricFields(), &MetricSpec::scale), "scale");
    EXPECT_EQ(getMemberKey(getMetricFields(), &getConditionFields), "when");
}

// Verify get and set reach the member: an optional function reads as absent until set, a
// required one is read where it lives.
TEST(FieldKeys, FunctionFieldReadsAndWritesItsMember) {
    const auto find = [](const std::string& key) {
        for (const FunctionField<ContactLaw>& f : getContactLawFunctionFields())
            if (f.key == key) return f;
        throw std::runtime_error("no field " + key);
    };
    const FunctionField<ContactLaw> damping = find("damping");
    const FunctionField<ContactLaw> force = find("force");
    ContactLaw c;
    EXPECT_EQ(damping.get(c), nullptr);
    NamedFunction f;
    f.name = "pad_damping";
    damping.set(c, f);
    ASSERT_TRUE(c.damping.has_value());
    ASSERT_NE(damping.get(c), nullptr);
    EXPECT_EQ(damping.get(c)->name, "pad_damping");
    EXPECT_EQ(force.get(c), &c.force);
    f.name = "pad";
    force.set(c, f);
    EXPECT_EQ(c.force.name, "pad");
    EXPECT_FALSE(c.rate_factor.has_value());  // the other members untouched
}

}  // namespace
}  // namespace atb::io
