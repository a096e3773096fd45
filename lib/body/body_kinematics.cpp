#include "body/body_kinematics.h"

namespace atb::body {

void BodyKinematicsCache::realizeTopology(SimTK::State& s) const {
    m_snapshot = s.allocateCacheEntry(m_forces.getMySubsystemIndex(), SimTK::Stage::Velocity,
                                      new SimTK::Value<BodySnapshot>());
}

// The type is known from the allocation, so no checked downcast (a dynamic_cast in the Debian
// build).
void BodyKinematicsCache::realizeVelocity(const SimTK::State& s) const {
    BodySnapshot& snapshot = static_cast<SimTK::Value<BodySnapshot>&>(
                                 s.updCacheEntry(m_forces.getMySubsystemIndex(), m_snapshot))
                                 .upd();
    const SimTK::SimbodyMatterSubsystem& matter = getMatter();
    const int n = matter.getNumBodies();
    snapshot.X_GB.resize(n);
    snapshot.V_GB.resize(n);
    for (SimTK::MobilizedBodyIndex i(0); i < n; ++i) {
        const SimTK::MobilizedBody& body = matter.getMobilizedBody(i);
        snapshot.X_GB[i] = body.getBodyTransform(s);
        snapshot.V_GB[i] = body.getBodyVelocity(s);
    }
}

BodyKinematics BodyKinematicsCache::getKinematics(const SimTK::State& s) const {
    return BodyKinematics(static_cast<const SimTK::Value<BodySnapshot>&>(
                              s.getCacheEntry(m_forces.getMySubsystemIndex(), m_snapshot))
                              .get());
}

const BodyKinematicsCache& addBodyKinematics(SimTK::GeneralForceSubsystem& forces) {
    auto* cache = new BodyKinematicsCache(forces);
    SimTK::Force::Custom(forces, cache);  // the force element owns the implementation
    return *cache;
}

}  // namespace atb::body
