#include "study/attachment_displacement.h"

#include <algorithm>

#include "body/frames.h"
#include "body/posture.h"
#include "model/input_error.h"

namespace atb::study {

Vector3 calcDisplacedPoint(const Vector3& p_S_P, const Vector3& p_S_J, double fraction) {
    Vector3 out{};
    for (int i = 0; i < 3; ++i) out[i] = p_S_J[i] + (1 + fraction) * (p_S_P[i] - p_S_J[i]);
    return out;
}

Vector3 calcJointCentreIn(const Experiment& e, const Joint& joint, const std::string& segment) {
    if (segment == joint.proximal) return joint.p_P_J_m;
    if (segment == joint.distal) return joint.p_D_J_m;
    const std::map<std::string, SimTK::Transform> X_GS =
        body::calcSegmentPoses(e.body, e.posture, e.selection.base);
    const SimTK::Vec3 p_G_J = X_GS.at(joint.proximal) * body::toVec3(joint.p_P_J_m);
    const SimTK::Vec3 p_S_J = segment == "ground" ? p_G_J : ~X_GS.at(segment) * p_G_J;
    return {p_S_J[0], p_S_J[1], p_S_J[2]};
}

void displaceAttachments(Experiment& e, const AttachmentDisplacement& d) {
    const Joint* joint = e.body.findJoint(d.joint);
    if (!joint)
        throw InputError(e.source_file + ": no joint '" + d.joint +
                         "' to displace attachments from");
    for (const std::string& id : d.muscles) {
        const auto muscle = std::find_if(e.musculature.muscles.begin(), e.musculature.muscles.end(),
                                         [&](const MuscleSpec& m) { return m.id == id; });
        if (muscle == e.musculature.muscles.end())
            throw InputError(e.source_file + ": no muscle '" + id + "' to displace");
        for (auto [point, fraction] : {std::pair{&muscle->path.front(), d.origin_fraction},
                                       std::pair{&muscle->path.back(), d.insertion_fraction}}) {
            if (fraction == 0) continue;
            point->p_S_m = calcDisplacedPoint(
                point->p_S_m, calcJointCentreIn(e, *joint, point->segment), fraction);
        }
    }
}

}  // namespace atb::study
