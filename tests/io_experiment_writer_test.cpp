// lib/io/experiment_writer.h: the resolved experiment loads back to the same Experiment, field by
// field, for every experiment in experiments/ and for one built to touch every field.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "io/experiment_loader.h"
#include "io/experiment_writer.h"
#include "io/yaml_node.h"

namespace atb::io {
namespace {

constexpr double kRelativeRoundoff = 1e-12;

// Both sides of every musculature mechanism: a correction on the mirrored side, a second file
// published on the left and mirrored to the right with a via point, a ground point, a repeated
// group and file-level parameters in other units, and overrides on all, a group and a muscle.
const std::string kExperimentYaml = std::string(R"(
name: writer_round_trip
description: "every field of the resolved writer: ~ null, true, #"
body:
  file: )") + ATB_SOURCE_DIR + R"(/bodies/gebod_50th_male.yaml
  segments: [RUA, RLA]
  base: RUA
  base_joint: free
  locked_joints: [RE]
posture:
  base_position: [0.1 m, 2 in, -30 cm]
  segments:
    RUA: {yaw: 5 deg, pitch: -10 deg, roll: 0.1 rad}
    RLA: {pitch: -80 deg}
musculature:
  - file: )" + ATB_SOURCE_DIR + R"(/muscles/elbow.yaml
    side: both
    corrections: {brachialis_l: origin_distal_half}
  - side: right
    include: [deltoid_anterior_r]
    inline:
      region: shoulder_test
      units: {length: in, force: lbf, time: ms}
      side: left
      defaults: {variant: atb1989, ftyp1: 30, rectim: 80, latch_release: 150}
      groups:
        - {name: elbow_flexors, antagonists: [elbow_extensors]}
        - {name: shoulder_flexors, action: flexion, antagonists: []}
      muscles:
        - muscle: deltoid
          section: anterior
          group: shoulder_flexors
          fscale: 50
          origin: {segment: ground, point: [1, -2, 3]}
          via: [{segment: LUA, point: [0.5, -0.25, -1]}, {segment: UT, point: [0, -6, -4]}]
          insertion: {segment: LUA, point: [0.3, -0.7, 2]}
          del: 20
          start_recruited: yes
          pre_strain: 0.1
        - muscle: deltoid
          section: posterior
          fscale: 40
          origin: {segment: UT, point: [-1, -6, -4]}
          insertion: {segment: LUA, point: [-0.3, -0.7, 2]}
muscle_parameters:
  all: {ftyp1: 40}
  groups: {elbow_extensors: {fmu: 30, rectim: 0.05, del: 0.01}}
  muscles:
    brachialis_r: {rest_length: 12 cm, pre_strain: 0.05, latch_release: 0.2, start_recruited: true,
                   variant: atb1989}
voluntary_groups: [elbow_flexors, shoulder_flexors]
loading:
  gravity: [0, 0.5 in/s^2, 1 g]
  added_masses:
    - {name: dumbbell, segment: RLA, point: [0 in, 0.1 in, 8 in], mass: 10 lb}
    - {name: cuff, segment: RUA, point: [0.01, 0, 0], mass: 300 g}
simulation: {duration: 300 ms, output_interval: 1 ms, integrator: rk_feldberg, accuracy: 1e-7,
             max_step: 0.5 ms}
outputs:
  segment_angles:
    - {name: elbow_angle, segments: [RUA, RLA], axis: z, included: true}
    - {name: arm_x, segments: [UT, RUA], axis: x}
  sums:
    - {name: both_angles, columns: [elbow_angle, arm_x]}
metrics:
  - {name: early, quantity: elbow_angle, at: 100 ms, reference: 12.5, reference_note: "Fig. 3: 12.5"}
  - {name: highest, quantity: arm_x, peak: max}
  - {name: lowest, quantity: arm_x, peak: min, reference: -1}
  - {name: lift_off, quantity: time, when: {quantity: elbow_angle, rises_above: 1.2}}
  - {name: drop, quantity: elbow_angle, when: {quantity: arm_x, falls_below: -0.3}}
)";

void expectClose(double expected, double actual, const std::string& field) {
    EXPECT_LE(std::abs(actual - expected),
              kRelativeRoundoff * std::max(std::abs(expected), std::abs(actual)))
        << field << ": expected " << expected << ", got " << actual;
}

void expectClose(const Vector3& expected, const Vector3& actual, const std::string& field) {
    for (int i = 0; i < 3; ++i) expectClose(expected[i], actual[i], field + "[" + std::to_string(i) + "]");
}

void expectClose(const std::optional<double>& expected, const std::optional<double>& actual,
                 const std::string& field) {
    ASSERT_EQ(expected.has_value(), actual.has_value()) << field;
    if (expected) expectClose(*expected, *actual, field);
}

void expectSegmentsEqual(const Segment& a, const Segment& b) {
    SCOPED_TRACE("segment " + a.name);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.number, b.number);
    EXPECT_EQ(a.description, b.description);
    EXPECT_EQ(a.mirror, b.mirror);
    expectClose(a.mass_kg, b.mass_kg, "mass_kg");
    expectClose(a.principal_inertia_kgm2, b.principal_inertia_kgm2, "principal_inertia_kgm2");
    expectClose(a.principal_axes_ypr_rad, b.principal_axes_ypr_rad, "principal_axes_ypr_rad");
    expectClose(a.contact_ellipsoid.semi_axes_m, b.contact_ellipsoid.semi_axes_m, "semi_axes_m");
    expectClose(a.contact_ellipsoid.p_S_center_m, b.contact_ellipsoid.p_S_center_m, "p_S_center_m");
}

void expectSpringsEqual(const JointSpring& a, const JointSpring& b, const std::string& which) {
    expectClose(a.k1_Nm_per_rad, b.k1_Nm_per_rad, which + ".k1");
    expectClose(a.k2_Nm_per_rad2, b.k2_Nm_per_rad2, which + ".k2");
    expectClose(a.k3_Nm_per_rad3, b.k3_Nm_per_rad3, which + ".k3");
    expectClose(a.energy_dissipation, b.energy_dissipation, which + ".energy_dissipation");
    expectClose(a.stop_angle_rad, b.stop_angle_rad, which + ".stop_angle_rad");
}

void expectJointsEqual(const Joint& a, const Joint& b) {
    SCOPED_TRACE("joint " + a.name);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.number, b.number);
    EXPECT_EQ(a.proximal, b.proximal);
    EXPECT_EQ(a.distal, b.distal);
    EXPECT_EQ(a.type, b.type);
    expectClose(a.p_P_J_m, b.p_P_J_m, "p_P_J_m");
    expectClose(a.p_D_J_m, b.p_D_J_m, "p_D_J_m");
    expectClose(a.ypr_P_J_rad, b.ypr_P_J_rad, "ypr_P_J_rad");
    expectClose(a.ypr_D_J_rad, b.ypr_D_J_rad, "ypr_D_J_rad");
    expectSpringsEqual(a.flexure, b.flexure, "flexure");
    expectSpringsEqual(a.torsion, b.torsion, "torsion");
    expectClose(a.damping.viscous_Nms_per_rad, b.damping.viscous_Nms_per_rad, "viscous");
    expectClose(a.damping.coulomb_Nm, b.damping.coulomb_Nm, "coulomb");
    expectClose(a.damping.coulomb_full_velocity_rad_per_s, b.damping.coulomb_full_velocity_rad_per_s,
                "coulomb_full_velocity");
}

// source_file is where the data was read from, so it differs by design.
void expectBodiesEqual(const Body& a, const Body& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.description, b.description);
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (std::size_t i = 0; i < a.segments.size(); ++i) expectSegmentsEqual(a.segments[i], b.segments[i]);
    ASSERT_EQ(a.joints.size(), b.joints.size());
    for (std::size_t i = 0; i < a.joints.size(); ++i) expectJointsEqual(a.joints[i], b.joints[i]);
}

void expectSelectionsEqual(const BodySelection& a, const BodySelection& b) {
    EXPECT_EQ(a.segments, b.segments);
    EXPECT_EQ(a.base, b.base);
    EXPECT_EQ(a.base_joint, b.base_joint);
    EXPECT_EQ(a.locked_joints, b.locked_joints);
}

void expectPosturesEqual(const Posture& a, const Posture& b) {
    expectClose(a.p_G_base_m, b.p_G_base_m, "posture.p_G_base_m");
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (const auto& [name, o] : a.segments) {
        ASSERT_EQ(b.segments.count(name), 1u) << "posture segment " << name;
        expectClose(o.ypr_rad, b.segments.at(name).ypr_rad, "posture." + name);
    }
}

void expectMusclesEqual(const MuscleSpec& a, const MuscleSpec& b) {
    SCOPED_TRACE("muscle " + a.id);
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.muscle, b.muscle);
    EXPECT_EQ(a.section, b.section);
    EXPECT_EQ(a.side, b.side);
    EXPECT_EQ(a.group, b.group);
    EXPECT_EQ(a.region, b.region);
    expectClose(a.fscale_N, b.fscale_N, "fscale_N");
    ASSERT_EQ(a.path.size(), b.path.size());
    for (std::size_t i = 0; i < a.path.size(); ++i) {
        EXPECT_EQ(a.path[i].segment, b.path[i].segment) << "path[" << i << "]";
        expectClose(a.path[i].p_S_m, b.path[i].p_S_m, "path[" + std::to_string(i) + "]");
    }
    expectClose(a.motor_units.ftyp1_percent, b.motor_units.ftyp1_percent, "ftyp1");
    expectClose(a.motor_units.fmu_percent, b.motor_units.fmu_percent, "fmu");
    expectClose(a.motor_units.rectim_s, b.motor_units.rectim_s, "rectim");
    expectClose(a.motor_units.del_s, b.motor_units.del_s, "del");
    EXPECT_EQ(a.variant, b.variant);
    expectClose(a.rest_length_m, b.rest_length_m, "rest_length");
    expectClose(a.pre_strain, b.pre_strain, "pre_strain");
    EXPECT_EQ(a.start_recruited, b.start_recruited);
    expectClose(a.latch_release_s, b.latch_release_s, "latch_release");
    expectClose(a.clasp_knife_rate_per_s, b.clasp_knife_rate_per_s, "clasp_knife_rate");
    EXPECT_EQ(a.note, b.note);
}

void expectMusculaturesEqual(const Musculature& a, const Musculature& b) {
    ASSERT_EQ(a.muscles.size(), b.muscles.size());
    for (std::size_t i = 0; i < a.muscles.size(); ++i) expectMusclesEqual(a.muscles[i], b.muscles[i]);
    ASSERT_EQ(a.groups.size(), b.groups.size());
    for (std::size_t i = 0; i < a.groups.size(); ++i) {
        EXPECT_EQ(a.groups[i].name, b.groups[i].name);
        EXPECT_EQ(a.groups[i].antagonists, b.groups[i].antagonists) << a.groups[i].name;
    }
}

void expectLoadingsEqual(const Loading& a, const Loading& b) {
    expectClose(a.gravity_G_m_per_s2, b.gravity_G_m_per_s2, "gravity");
    ASSERT_EQ(a.added_masses.size(), b.added_masses.size());
    for (std::size_t i = 0; i < a.added_masses.size(); ++i) {
        const AddedMass& x = a.added_masses[i];
        const AddedMass& y = b.added_masses[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.segment, y.segment);
        expectClose(x.p_S_m, y.p_S_m, "added mass " + x.name + " point");
        expectClose(x.mass_kg, y.mass_kg, "added mass " + x.name + " mass");
    }
}

void expectSimulationsEqual(const SimulationSettings& a, const SimulationSettings& b) {
    expectClose(a.duration_s, b.duration_s, "duration");
    expectClose(a.output_interval_s, b.output_interval_s, "output_interval");
    EXPECT_EQ(a.integrator, b.integrator);
    expectClose(a.accuracy, b.accuracy, "accuracy");
    expectClose(a.max_step_s, b.max_step_s, "max_step");
}

void expectSegmentAnglesEqual(const std::vector<SegmentAngleOutput>& a,
                              const std::vector<SegmentAngleOutput>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        SCOPED_TRACE("segment angle " + a[i].name);
        EXPECT_EQ(a[i].name, b[i].name);
        EXPECT_EQ(a[i].segment_a, b[i].segment_a);
        EXPECT_EQ(a[i].segment_b, b[i].segment_b);
        EXPECT_EQ(a[i].axis, b[i].axis);
        EXPECT_EQ(a[i].included, b[i].included);
    }
}

// source_location points into the file a metric was read from, so it differs by design.
void expectMetricsEqual(const MetricSpec& a, const MetricSpec& b) {
    SCOPED_TRACE("metric " + a.name);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.quantity, b.quantity);
    EXPECT_EQ(a.kind, b.kind);
    expectClose(a.time_s, b.time_s, "time_s");
    EXPECT_EQ(a.condition_quantity, b.condition_quantity);
    EXPECT_EQ(a.direction, b.direction);
    expectClose(a.threshold, b.threshold, "threshold");
    expectClose(a.reference, b.reference, "reference");
    EXPECT_EQ(a.reference_note, b.reference_note);
}

void expectExperimentsEqual(const Experiment& a, const Experiment& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.description, b.description);
    expectBodiesEqual(a.body, b.body);
    expectSelectionsEqual(a.selection, b.selection);
    expectPosturesEqual(a.posture, b.posture);
    expectMusculaturesEqual(a.musculature, b.musculature);
    EXPECT_EQ(a.voluntary_groups, b.voluntary_groups);
    expectLoadingsEqual(a.loading, b.loading);
    expectSimulationsEqual(a.simulation, b.simulation);
    expectSegmentAnglesEqual(a.segment_angles, b.segment_angles);
    ASSERT_EQ(a.sums.size(), b.sums.size());
    for (std::size_t i = 0; i < a.sums.size(); ++i) {
        EXPECT_EQ(a.sums[i].name, b.sums[i].name);
        EXPECT_EQ(a.sums[i].columns, b.sums[i].columns);
    }
    ASSERT_EQ(a.metrics.size(), b.metrics.size());
    for (std::size_t i = 0; i < a.metrics.size(); ++i) expectMetricsEqual(a.metrics[i], b.metrics[i]);
}

void expectRoundTrip(const Experiment& original) {
    const std::string text = writeResolvedExperiment(original);
    Experiment reloaded;
    ASSERT_NO_THROW(reloaded = loadExperiment(YamlNode::parse(text, "resolved"))) << text;
    expectExperimentsEqual(original, reloaded);
    EXPECT_EQ(writeResolvedExperiment(original), text) << "writing twice gave different text";
}

const MuscleSpec& findMuscle(const Experiment& e, const std::string& id) {
    for (const MuscleSpec& m : e.musculature.muscles)
        if (m.id == id) return m;
    throw std::runtime_error("no muscle " + id);
}

TEST(ExperimentWriter, BuiltExperimentRoundTrips) {
    const Experiment e = loadExperiment(YamlNode::parse(kExperimentYaml, "writer_test.yaml"));
    // The fixture touches what it is meant to.
    ASSERT_EQ(e.musculature.muscles.size(), 21u);
    ASSERT_EQ(e.musculature.groups.size(), 5u);
    EXPECT_NE(findMuscle(e, "brachialis_l").note.find("origin_distal_half"), std::string::npos);
    EXPECT_TRUE(findMuscle(e, "brachialis_r").rest_length_m.has_value());
    const MuscleSpec& deltoid = findMuscle(e, "deltoid_anterior_r");
    EXPECT_EQ(deltoid.path.size(), 4u);
    EXPECT_EQ(deltoid.path[1].segment, "RUA");
    EXPECT_EQ(deltoid.variant, MuscleVariant::Atb1989);
    EXPECT_TRUE(deltoid.latch_release_s.has_value());
    expectRoundTrip(e);
}

TEST(ExperimentWriter, HeaderSaysGeneratedResolvedAndSI) {
    const Experiment e = loadExperiment(YamlNode::parse(kExperimentYaml, "writer_test.yaml"));
    const std::string text = writeResolvedExperiment(e);
    EXPECT_EQ(text.rfind("# Generated", 0), 0u) << text.substr(0, 200);
    EXPECT_NE(text.find("resolved"), std::string::npos);
    EXPECT_NE(text.find("SI"), std::string::npos);
}

TEST(ExperimentWriter, ShippedExperimentsRoundTrip) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(ATB_SOURCE_DIR) / "experiments";
    std::vector<fs::path> files;
    if (fs::is_directory(folder))
        for (const fs::directory_entry& f : fs::directory_iterator(folder))
            if (f.path().extension() == ".yaml") files.push_back(f.path());
    if (files.empty()) GTEST_SKIP() << "no experiments in " << folder;
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        expectRoundTrip(loadExperimentFile(file.string()));
    }
}

}  // namespace
}  // namespace atb::io
