#pragma once
// The Simbody layer of ATB B.5 joint locking (body/joint_lock_law.h): one triggered event per
// joint that can lock. A lock is MobilizedBody::lock at the position level; the moment it
// carries is the mobilizer's prescribed-motion force (getTauAsVector), known at
// Stage::Acceleration, so the witness is evaluated there. Locking is a perfectly plastic impact:
// the impulse that stops the joint's relative motion acts on the whole tree (below), so momentum
// is kept and kinetic energy can only drop. If the lock cannot hold the joint at that instant
// (|M_lock| > T_lock) it lets go at once; the joint then stays free until it next slows down.

#include "simbody_headers.h"

#include "body/body_builder.h"
#include "body/joint_lock_law.h"

namespace atb::body {

class JointLockEvent : public SimTK::TriggeredEventHandler {
public:
    // `joint` is a tree joint (not closing, not locked for the run) with a lock.
    explicit JointLockEvent(const SimulatedJoint& joint);

    SimTK::Real getValue(const SimTK::State& s) const override;
    void handleEvent(SimTK::State& s, SimTK::Real accuracy, bool& shouldTerminate) const override;

    // Applies the rule once to a State that starts the run (joints start unlocked).
    void initialize(SimTK::State& s) const;

    bool isLocked(const SimTK::State& s) const { return m_joint.mobilizer.isLocked(s); }
    // |T_passive|, |omega| and, while locked, |M_lock|; the State realized to Acceleration.
    JointLockInputs calcInputs(const SimTK::State& s) const;
    const JointLock& getLock() const { return *m_joint.frames.joint->lock; }

private:
    // Stops the joint with the plastic impulse, locks it, and unlocks again if it cannot hold.
    void lock(SimTK::State& s) const;

    SimulatedJoint m_joint;
};

// Sets the joint's relative speeds u_J to zero by an impulse E lambda on its mobilities that
// acts through the tree: du = -M^-1 E (E' M^-1 E)^-1 u_J, E selecting the joint's mobilities
// (the impact law of a perfectly plastic lock). The kinetic energy drops by
// u_J' (E' M^-1 E)^-1 u_J / 2 >= 0. Constraints (closed loops) are not part of M^-1 here:
// Simbody's projection after the event restores them. The State is realized to Velocity.
void applyLockImpulse(SimTK::State& s, const SimTK::MobilizedBody& mobilizer);

}  // namespace atb::body
