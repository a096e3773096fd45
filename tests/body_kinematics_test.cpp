// The per-realization snapshot of the bodies' poses and velocities (body/body_kinematics.h): on a
// two-body chain in a tumbling, moving configuration, every station function returns exactly what
// the MobilizedBody call it replaces returns, and a new configuration gives a new snapshot.

#include <gtest/gtest.h>

#include <cmath>

#include "body/body_kinematics.h"

namespace atb::body {
namespace {

using SimTK::MobilizedBody;
using SimTK::State;
using SimTK::Vec3;

struct ChainRig {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    MobilizedBody::Free trunk;
    MobilizedBody::Ball limb;
    const BodyKinematicsCache& kinematics;

    ChainRig()
        : trunk(matter.Ground(), SimTK::Body::Rigid(SimTK::MassProperties(
                                     5, Vec3(0.01, 0, 0), SimTK::UnitInertia(0.1, 0.2, 0.15)))),
          limb(trunk, SimTK::Transform(Vec3(0.2, 0.1, 0)),
               SimTK::Body::Rigid(SimTK::MassProperties(2, Vec3(0), SimTK::UnitInertia(0.05))),
               SimTK::Transform(Vec3(0, -0.3, 0))),
          kinematics(addBodyKinematics(forces)) {
        system.realizeTopology();
    }

    State makeState(double phase) const {
        State s = system.getDefaultState();
        for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] = 0.3 * std::sin(phase + i);
        for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = 1.7 * std::cos(2 * phase + i);
        system.realize(s, SimTK::Stage::Velocity);
        return s;
    }
};

void expectSameKinematics(const ChainRig& rig, const State& s) {
    const BodyKinematics k = rig.kinematics.getKinematics(s);
    const Vec3 p_B(0.05, -0.12, 0.31), p_G(-0.4, 0.25, 0.6), force_G(3, -1, 2);
    const MobilizedBody* bodies[] = {&rig.trunk, &rig.limb};
    for (const MobilizedBody* b : bodies) {
        EXPECT_EQ(k.getBodyTransform(*b).p(), b->getBodyTransform(s).p());
        EXPECT_EQ(k.getBodyTransform(*b).R(), b->getBodyTransform(s).R());
        EXPECT_EQ(k.getBodyVelocity(*b), b->getBodyVelocity(s));
        EXPECT_EQ(k.getBodyAngularVelocity(*b), b->getBodyAngularVelocity(s));
        EXPECT_EQ(k.findStationLocationInGround(*b, p_B), b->findStationLocationInGround(s, p_B));
        EXPECT_EQ(k.findStationAtGroundPoint(*b, p_G), b->findStationAtGroundPoint(s, p_G));
        EXPECT_EQ(k.findStationVelocityInGround(*b, p_B), b->findStationVelocityInGround(s, p_B));
        const SimTK::SpatialVec zero(Vec3(0), Vec3(0));
        SimTK::Vector_<SimTK::SpatialVec> ours(rig.matter.getNumBodies(), zero);
        SimTK::Vector_<SimTK::SpatialVec> simbodys(rig.matter.getNumBodies(), zero);
        k.applyForceToBodyPoint(*b, p_B, force_G, ours);
        b->applyForceToBodyPoint(s, p_B, force_G, simbodys);
        EXPECT_EQ(ours[b->getMobilizedBodyIndex()], simbodys[b->getMobilizedBodyIndex()]);
    }
}

TEST(BodyKinematics, StationFunctionsAreSimbodysBitForBit) {
    const ChainRig rig;
    expectSameKinematics(rig, rig.makeState(0.4));
}

TEST(BodyKinematics, FollowsANewConfigurationOfTheSameState) {
    const ChainRig rig;
    State s = rig.makeState(0.4);
    const Vec3 p_G_before = rig.kinematics.getKinematics(s).getBodyTransform(rig.limb).p();
    s.updQ()[0] += 0.2;  // backs the State up to Stage::Time; realizing refills the snapshot
    rig.system.realize(s, SimTK::Stage::Velocity);
    expectSameKinematics(rig, s);
    EXPECT_NE(rig.kinematics.getKinematics(s).getBodyTransform(rig.limb).p(), p_G_before);
}

TEST(BodyKinematics, NeedsTheStateRealizedToVelocity) {
    const ChainRig rig;
    State s = rig.makeState(0.4);
    s.updU()[0] += 1;  // back to Stage::Position
    EXPECT_ANY_THROW(rig.kinematics.getKinematics(s));
}

}  // namespace
}  // namespace atb::body
