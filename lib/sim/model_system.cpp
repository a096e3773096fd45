#include "sim/model_system.h"

#include <algorithm>
#include <limits>

#include "body/frames.h"
#include "model/input_error.h"
#include "muscle/muscle.h"

namespace atb::sim {

using SimTK::Vec3;

ModelSystem::ModelSystem(const Experiment& experiment)
    : m_experiment(experiment), m_matter(m_system), m_forces(m_system),
      m_body(body::buildBody(m_matter, m_forces, m_experiment)) {
    SimTK::Force::Gravity(m_forces, m_matter, body::toVec3(m_experiment.loading.gravity_G_m_per_s2));
    addMuscles();
    m_system.realizeTopology();
}

double calcRestLength(const MuscleSpec& spec, const body::BuiltBody& body) {
    if (spec.rest_length_m) return *spec.rest_length_m;
    double length = 0;
    for (std::size_t i = 0; i + 1 < spec.path.size(); ++i) {
        const auto posed = [&](const PathPoint& p) {
            const Vec3 p_S = body::toVec3(p.p_S_m);
            return p.segment == "ground" ? p_S : body.getPosturePose(p.segment) * p_S;
        };
        length += (posed(spec.path[i + 1]) - posed(spec.path[i])).norm();
    }
    if (!(length > 0))
        throw InputError("muscle " + spec.id + ": its path has zero length in the posture");
    return length / (1 + spec.pre_strain.value_or(0));
}

// Reciprocal inhibition (section IV.C): while a voluntary group recruits, the commands of its
// antagonists are 0. The muscle is inhibited from the earliest start of any agonist.
double ModelSystem::calcInhibitionTime(const MuscleSpec& spec) const {
    double from = std::numeric_limits<double>::infinity();
    for (const MuscleGroup& g : m_experiment.musculature.groups) {
        const bool voluntary = std::count(m_experiment.voluntary_groups.begin(),
                                          m_experiment.voluntary_groups.end(), g.name) > 0;
        const bool antagonist = std::count(g.antagonists.begin(), g.antagonists.end(), spec.group) > 0;
        if (!voluntary || !antagonist) continue;
        for (const MuscleSpec& agonist : m_experiment.musculature.muscles)
            if (agonist.group == g.name && agonist.motor_units.fmu_percent > 0)
                from = std::min(from, agonist.start_recruited ? 0.0 : agonist.motor_units.del_s);
    }
    return from;
}

muscle::MuscleForceConfig ModelSystem::makeMuscleConfig(const MuscleSpec& spec) {
    muscle::MuscleForceConfig config;
    config.id = spec.id;
    config.fscale_N = spec.fscale_N;
    for (const PathPoint& p : spec.path) {
        const auto [mobod, p_B] = m_body.findStation(p.segment, body::toVec3(p.p_S_m));
        config.path.push_back({mobod, p_B});
    }
    config.variant = spec.variant;
    try {
        config.command = muscle::applyInputRules(spec.id, spec.motor_units, m_warnings);
    } catch (const std::invalid_argument& e) {
        throw InputError(m_experiment.source_file + ": " + e.what());
    }
    config.rest_length_m = calcRestLength(spec, m_body);
    config.start_recruited = spec.start_recruited;
    config.latch_release_s = spec.latch_release_s;
    config.inhibited_from_s = calcInhibitionTime(spec);
    if (spec.start_recruited && spec.motor_units.del_s > 0)
        m_warnings.push_back(spec.id + ": starts recruited, so its delay DEL " +
                             std::to_string(spec.motor_units.del_s) + " s has no effect");
    return config;
}

void ModelSystem::addMuscles() {
    for (const MuscleSpec& spec : m_experiment.musculature.muscles) {
        const muscle::AddedMuscle added = muscle::addMuscle(m_system, m_forces, makeMuscleConfig(spec));
        m_muscles.push_back(&added.force);
        m_reflexes.push_back(&added.reflex);
    }
}

SimTK::State ModelSystem::makeInitialState() const {
    SimTK::State s = m_system.getDefaultState();
    m_body.setPosture(s);
    for (const muscle::MuscleForceImpl* m : m_muscles) m->initializeState(s);
    m_system.realize(s, SimTK::Stage::Dynamics);
    return s;
}

SimTK::Vector ModelSystem::calcMuscleGeneralizedForces(const SimTK::State& s) const {
    SimTK::Vector_<SimTK::SpatialVec> bodyForces(m_matter.getNumBodies(), SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector_<Vec3> particleForces;
    SimTK::Vector mobilityForces(s.getNU(), 0.0);
    for (const muscle::MuscleForceImpl* m : m_muscles)
        m->calcForce(s, bodyForces, particleForces, mobilityForces);
    SimTK::Vector generalized;
    m_matter.multiplyBySystemJacobianTranspose(s, bodyForces, generalized);
    return generalized + mobilityForces;
}

}  // namespace atb::sim
