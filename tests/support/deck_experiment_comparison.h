#pragma once
// Field-by-field comparison of two Experiments to round-off, for the deck tests: a converted deck
// against the same experiment written as YAML and loaded back. Source files differ by design and
// are not compared. Every mismatch names its field.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "io/added_mass_schema.h"
#include "io/environment_schema.h"
#include "io/joint_schema.h"
#include "io/loading_schema.h"
#include "io/metric_schema.h"
#include "io/muscle_parameter_schema.h"
#include "io/muscle_schema.h"
#include "io/output_schema.h"
#include "io/posture_schema.h"
#include "io/segment_schema.h"
#include "io/selection_schema.h"
#include "io/simulation_schema.h"
#include "model/experiment.h"
#include "support/joint_function_comparison.h"
#include "support/label_comparison.h"

namespace atb::testing {

class ExperimentComparison {
public:
    explicit ExperimentComparison(double relative = 1e-12) : m_relative(relative) {}

    void expectEqual(const Experiment& a, const Experiment& b) const {
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.description, b.description);
        expectBodies(a.body, b.body);
        for (const io::SelectionField& f : io::getSelectionFields())
            std::visit(
                [&](auto m) { EXPECT_EQ(a.selection.*m, b.selection.*m) << "body." << f.key; },
                f.member);
        expectPostures(a.posture, b.posture);
        expectMusculatures(a.musculature, b.musculature);
        for (const io::LoadingField& f : io::getLoadingFields())
            std::visit(
                [&](auto m) { expectValues(a.loading.*m, b.loading.*m, "loading." + f.key); },
                f.member);
        expectSimulations(a.simulation, b.simulation);
        expectEnvironments(a.environment, b.environment);
        expectOutputs(a, b);
    }

private:
    void expectNumbers(double a, double b, const std::string& field) const {
        if (a == b) return;  // also equal infinities
        EXPECT_LE(std::abs(a - b), m_relative * std::max(std::abs(a), std::abs(b)))
            << field << ": " << a << " vs " << b;
    }

    void expectVectors(const Vector3& a, const Vector3& b, const std::string& field) const {
        for (int i = 0; i < 3; ++i)
            expectNumbers(a[i], b[i], field + "[" + std::to_string(i) + "]");
    }

    // Numbers and vectors to round-off, the rest exactly.
    template <class V>
    void expectValues(const V& a, const V& b, const std::string& f) const {
        EXPECT_EQ(a, b) << f;
    }

    void expectValues(double a, double b, const std::string& f) const { expectNumbers(a, b, f); }

    void expectValues(const Vector3& a, const Vector3& b, const std::string& f) const {
        expectVectors(a, b, f);
    }

    void expectValues(const std::optional<double>& a, const std::optional<double>& b,
                      const std::string& f) const {
        expectOptional(a, b, f);
    }

    void expectValues(const std::vector<AddedMass>& a, const std::vector<AddedMass>& b,
                      const std::string& f) const {
        ASSERT_EQ(a.size(), b.size()) << f;
        for (std::size_t i = 0; i < a.size(); ++i)
            for (const io::AddedMassField& k : io::getAddedMassFields())
                std::visit(
                    [&](auto m) {
                        expectValues(a[i].*m, b[i].*m, f + "[" + std::to_string(i) + "]." + k.key);
                    },
                    k.member);
    }

    void expectOptional(const std::optional<double>& a, const std::optional<double>& b,
                        const std::string& field) const {
        ASSERT_EQ(a.has_value(), b.has_value()) << field;
        if (a) expectNumbers(*a, *b, field);
    }

    template <class T>
    void expectJointNumbers(const std::vector<io::JointNumberField<T>>& fields, const T& a,
                            const T& b, const std::string& field) const {
        for (const io::JointNumberField<T>& f : fields)
            expectNumbers(a.*f.member, b.*f.member, field + "." + f.key);
    }

    void expectSegments(const Segment& a, const Segment& b) const {
        const std::string f = "segment " + a.name;
        expectLabelsEqual(io::getSegmentLabelFields(), a, b, f);
        const io::SegmentMassField& mass = io::getSegmentMassField();
        expectNumbers(a.*mass.member, b.*mass.member, f + "." + mass.key);
        for (const io::SegmentVectorField& v : io::getSegmentVectorFields())
            expectVectors(v.get(a), v.get(b), f + "." + v.key);
    }

    void expectJoints(const Joint& a, const Joint& b) const {
        const std::string f = "joint " + a.name;
        expectLabelsEqual(io::getJointLabelFields(), a, b, f);
        const io::EnumField<Joint, JointType>& type = io::getJointTypeField();
        EXPECT_EQ(a.*type.member, b.*type.member) << f << "." << type.key;
        for (const io::JointVectorField& v : io::getJointVectorFields())
            expectVectors(a.*v.member, b.*v.member, f + "." + v.key);
        for (const io::JointTorqueField& t : io::getJointTorqueFields()) {
            expectJointNumbers(io::getJointSpringFields(), a.*t.spring, b.*t.spring,
                               f + "." + t.key);
            expectJointFunctionsEqual(
                a.*t.function, b.*t.function, f + "." + t.function_key,
                [this](double x, double y, const std::string& g) { expectNumbers(x, y, g); });
        }
        const auto& damping = io::getJointDampingBlock();
        expectJointNumbers(damping.getFields(), a.*damping.member, b.*damping.member,
                           f + "." + damping.key);
        const auto& lock = io::getJointLockBlock();
        ASSERT_EQ((a.*lock.member).has_value(), (b.*lock.member).has_value())
            << f << "." << lock.key;
        if (a.*lock.member)
            expectJointNumbers(lock.getFields(), *(a.*lock.member), *(b.*lock.member),
                               f + "." + lock.key);
    }

    void expectBodies(const Body& a, const Body& b) const {
        expectLabelsEqual(io::getBodyLabelFields(), a, b, "body");
        ASSERT_EQ(a.segments.size(), b.segments.size());
        for (std::size_t i = 0; i < a.segments.size(); ++i)
            expectSegments(a.segments[i], b.segments[i]);
        ASSERT_EQ(a.joints.size(), b.joints.size());
        for (std::size_t i = 0; i < a.joints.size(); ++i) expectJoints(a.joints[i], b.joints[i]);
    }

    void expectValues(const std::map<std::string, SegmentOrientation>& a,
                      const std::map<std::string, SegmentOrientation>& b,
                      const std::string& f) const {
        ASSERT_EQ(a.size(), b.size()) << f;
        for (const auto& [name, o] : a) {
            ASSERT_EQ(b.count(name), 1u) << f << " " << name;
            for (const io::OrientationField& k : io::getOrientationFields())
                expectVectors(o.*k.member, b.at(name).*k.member, f + "." + name + "." + k.key);
        }
    }

    void expectValues(const std::optional<Seating>& a, const std::optional<Seating>& b,
                      const std::string& f) const {
        ASSERT_EQ(a.has_value(), b.has_value()) << f;
        if (!a) return;
        for (const io::SeatingField& k : io::getSeatingFields())
            std::visit([&](auto m) { expectValues((*a).*m, (*b).*m, f + "." + k.key); }, k.member);
    }

    void expectPostures(const Posture& a, const Posture& b) const {
        for (const io::PostureField& k : io::getPostureFields())
            std::visit([&](auto m) { expectValues(a.*m, b.*m, "posture." + k.key); }, k.member);
    }

    template <class Point>  // PathPoint or BeltPoint
    void expectPoints(const std::vector<Point>& a, const std::vector<Point>& b,
                      const std::string& f) const {
        ASSERT_EQ(a.size(), b.size()) << f;
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i].segment, b[i].segment) << f << "[" << i << "]";
            expectVectors(a[i].p_S_m, b[i].p_S_m, f + "[" + std::to_string(i) + "]");
        }
    }

    void expectOptionalFunctions(const std::optional<NamedFunction>& a,
                                 const std::optional<NamedFunction>& b,
                                 const std::string& f) const {
        ASSERT_EQ(a.has_value(), b.has_value()) << f;
        if (a) expectFunctions(*a, *b, f);
    }

    void expectUnloadings(const Unloading& a, const Unloading& b, const std::string& f) const {
        for (const io::UnloadingField& k : io::getUnloadingFields())
            expectOptionalFunctions(a.*k.member, b.*k.member, f + ".unloading." + k.key);
    }

    template <class T>
    void expectFields(const std::vector<io::FunctionField<T>>& fields, const T& a, const T& b,
                      const std::string& f) const {
        for (const io::FunctionField<T>& k : fields) {
            const NamedFunction* x = k.get(a);
            const NamedFunction* y = k.get(b);
            ASSERT_EQ(x != nullptr, y != nullptr) << f << "." << k.key;
            if (x) expectFunctions(*x, *y, f + "." + k.key);
        }
    }

    template <class T>
    void expectFields(const std::vector<io::NumberField<T>>& fields, const T& a, const T& b,
                      const std::string& f) const {
        for (const io::NumberField<T>& k : fields)
            expectNumbers(k.get(a), k.get(b), f + "." + k.key);
    }

    void expectMusculatures(const Musculature& a, const Musculature& b) const {
        ASSERT_EQ(a.muscles.size(), b.muscles.size());
        for (std::size_t i = 0; i < a.muscles.size(); ++i) {
            const MuscleSpec& m = a.muscles[i];
            const MuscleSpec& n = b.muscles[i];
            const std::string f = "muscle " + m.id;
            EXPECT_EQ(m.id, n.id);
            expectLabelsEqual(io::getMuscleLabelFields(), m, n, f);
            EXPECT_EQ(m.side, n.side) << f;
            EXPECT_EQ(m.region, n.region) << f;
            const io::MuscleForceField& force = io::getMuscleForceField();
            expectNumbers(m.*force.member, n.*force.member, f + "." + force.key);
            expectPoints(m.path, n.path, f + ".path");
            for (const io::MuscleNumberField& p : io::getMuscleNumberFields())
                expectOptional(p.get(m), p.get(n), f + "." + p.key);
            EXPECT_EQ(m.variant, n.variant) << f;
            EXPECT_EQ(m.start_recruited, n.start_recruited) << f;
        }
        ASSERT_EQ(a.groups.size(), b.groups.size());
        for (std::size_t i = 0; i < a.groups.size(); ++i)
            expectLabelsEqual(io::getMuscleGroupLabelFields(), a.groups[i], b.groups[i],
                              "group " + a.groups[i].name);
    }

    void expectSimulations(const SimulationSettings& a, const SimulationSettings& b) const {
        for (const io::SimulationField& f : io::getSimulationFields())
            expectNumbers(f.get(a), f.get(b), "simulation." + f.key);
        EXPECT_EQ(a.integrator, b.integrator);
    }

    void expectFunctions(const NamedFunction& a, const NamedFunction& b,
                         const std::string& f) const {
        EXPECT_EQ(a.name, b.name) << f;
        const Function1D& x = a.function;
        const Function1D& y = b.function;
        ASSERT_EQ(x.kind, y.kind) << f;
        expectNumbers(x.constant, y.constant, f + ".constant");
        ASSERT_EQ(x.points.size(), y.points.size()) << f;
        for (std::size_t i = 0; i < x.points.size(); ++i) {
            expectNumbers(x.points[i].first, y.points[i].first, f + ".x");
            expectNumbers(x.points[i].second, y.points[i].second, f + ".y");
        }
        ASSERT_EQ(x.coefficients.size(), y.coefficients.size()) << f;
        for (std::size_t i = 0; i < x.coefficients.size(); ++i)
            expectNumbers(x.coefficients[i], y.coefficients[i], f + ".c");
        if (x.kind == Function1D::Kind::Polynomial) {
            expectNumbers(x.x_min, y.x_min, f + ".x_min");
            expectNumbers(x.x_max, y.x_max, f + ".x_max");
        }
    }

    void expectContacts(const PlaneContact& a, const PlaneContact& b, const std::string& f) const {
        EXPECT_EQ(a.plane, b.plane) << f;
        EXPECT_EQ(a.segment, b.segment) << f;
        const ContactLaw& x = a;
        const ContactLaw& y = b;
        expectFields(io::getContactLawFunctionFields(), x, y, f);
        expectUnloadings(a.unloading, b.unloading, f);
        expectFields(io::getContactLawNumberFields(), x, y, f);
    }

    template <class V>
    void expectPlaneValues(const Plane& a, const Plane& b, V Plane::*m,
                           const std::string& f) const {
        EXPECT_EQ(a.*m, b.*m) << f;
    }

    void expectPlaneValues(const Plane& a, const Plane& b,
                           const std::vector<io::PlaneCorner>& (*getCorners)(),
                           const std::string& f) const {
        for (const io::PlaneCorner& c : getCorners())
            expectVectors(a.*c.member, b.*c.member, f + "." + c.name);
    }

    void expectPlaneValues(const Plane&, const Plane&, std::monostate, const std::string&) const {}

    void expectEnvironments(const Environment& a, const Environment& b) const {
        ASSERT_EQ(a.planes.size(), b.planes.size());
        for (std::size_t i = 0; i < a.planes.size(); ++i) {
            const std::string f = "plane " + a.planes[i].name;
            for (const io::PlaneField& k : io::getPlaneFields())
                std::visit(
                    [&](auto m) {
                        expectPlaneValues(a.planes[i], b.planes[i], m, f + "." + k.key);
                    },
                    k.member);
        }
        ASSERT_EQ(a.contacts.size(), b.contacts.size());
        for (std::size_t i = 0; i < a.contacts.size(); ++i)
            expectContacts(a.contacts[i], b.contacts[i], "contact " + std::to_string(i));
        ASSERT_EQ(a.belts.size(), b.belts.size());
        for (std::size_t i = 0; i < a.belts.size(); ++i) {
            const Belt& x = a.belts[i];
            const Belt& y = b.belts[i];
            const std::string f = "belt " + x.name;
            EXPECT_EQ(x.name, y.name);
            expectFields(io::getBeltFunctionFields(), x, y, f);
            expectFields(io::getBeltNumberFields(), x, y, f);
            expectPoints(x.points, y.points, f);
            expectUnloadings(x.unloading, y.unloading, f);
            for (std::size_t k = 0; k < std::min(x.points.size(), y.points.size()); ++k) {
                const std::string p = f + " point " + std::to_string(k);
                for (const io::FlagField<BeltPoint>& flag : io::getBeltPointFlagFields())
                    EXPECT_EQ(x.points[k].*flag.member, y.points[k].*flag.member)
                        << p << "." << flag.key;
                expectFields(io::getBeltPointFunctionFields(), x.points[k], y.points[k], p);
            }
        }
        ASSERT_EQ(a.pulse.has_value(), b.pulse.has_value());
        if (a.pulse) {
            for (const io::DirectionField<VehiclePulse>& k : io::getPulseDirectionFields())
                expectVectors((*a.pulse).*k.member, (*b.pulse).*k.member, "pulse." + k.key);
            expectFields(io::getPulseFunctionFields(), *a.pulse, *b.pulse, "pulse");
        }
        EXPECT_EQ(a.fixed_segments, b.fixed_segments);
    }

    template <class T, class V>
    void expectMembers(const T& a, const T& b, V T::*m, const std::string& f) const {
        expectValues(a.*m, b.*m, f);
    }

    template <class T>
    void expectMembers(const T& a, const T& b, const std::array<std::string T::*, 2>& pair,
                       const std::string& f) const {
        for (std::string T::*m : pair) EXPECT_EQ(a.*m, b.*m) << f;
    }

    template <class T>
    void expectOutputList(const std::vector<T>& a, const std::vector<T>& b,
                          const std::vector<io::OutputField<T>>& fields,
                          const std::string& what) const {
        ASSERT_EQ(a.size(), b.size()) << what;
        for (std::size_t i = 0; i < a.size(); ++i) {
            for (const io::OutputField<T>& f : fields) {
                const std::string field = what + " " + std::to_string(i) + "." + f.key;
                std::visit([&](const auto& m) { expectMembers(a[i], b[i], m, field); }, f.member);
            }
        }
    }

    void expectOutputs(const Experiment& a, const Experiment& b) const {
        EXPECT_EQ(a.segment_outputs, b.segment_outputs);
        expectOutputList(a.point_outputs, b.point_outputs, io::getPointOutputFields(), "point");
        expectOutputList(a.accelerometers, b.accelerometers, io::getAccelerometerFields(),
                         "accelerometer");
        expectOutputList(a.segment_angles, b.segment_angles, io::getSegmentAngleFields(),
                         "segment angle");
        expectOutputList(a.angular_outputs, b.angular_outputs, io::getAngularOutputFields(),
                         "angular");
        expectOutputList(a.joint_loads, b.joint_loads, io::getJointLoadOutputFields(),
                         "joint load");
        expectOutputList(a.sums, b.sums, io::getSumFields(), "sum");
        ASSERT_EQ(a.metrics.size(), b.metrics.size());
        for (std::size_t i = 0; i < a.metrics.size(); ++i)
            expectMetrics(a.metrics[i], b.metrics[i]);
    }

    template <class V>
    void expectMetricMembers(const MetricSpec& a, const MetricSpec& b, V MetricSpec::*m,
                             const std::string& f) const {
        expectValues(a.*m, b.*m, f);
    }

    void expectMetricMembers(const MetricSpec& a, const MetricSpec& b,
                             const io::ConditionFields& (*getFields)(),
                             const std::string& f) const {
        const io::ConditionFields& k = getFields();
        EXPECT_EQ(a.*k.quantity, b.*k.quantity) << f << "." << k.quantity_key;
        EXPECT_EQ(a.*k.direction, b.*k.direction) << f;
        expectNumbers(a.*k.threshold, b.*k.threshold, f + ".threshold");
    }

    // source_location (where the metric was read, a field of no list) differs by design.
    void expectMetrics(const MetricSpec& a, const MetricSpec& b) const {
        for (const io::MetricField& k : io::getMetricFields())
            std::visit(
                [&](auto m) { expectMetricMembers(a, b, m, "metric " + a.name + "." + k.key); },
                k.member);
    }

    double m_relative;
};

}  // namespace atb::testing
