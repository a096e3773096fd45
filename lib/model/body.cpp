#include "model/body.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace atb {

namespace {
template <class T, class Pred>
const T* findIf(const std::vector<T>& items, Pred pred) {
    const auto it = std::find_if(items.begin(), items.end(), pred);
    return it == items.end() ? nullptr : &*it;
}
}  // namespace

std::optional<Vector3> calcPointOnEllipsoid(const Ellipsoid& e, const Vector3& direction) {
    double q = 0;
    for (int i = 0; i < 3; ++i) q += std::pow(direction[i] / e.semi_axes_m[i], 2);
    if (!(q > 0)) return std::nullopt;
    const double lambda = 1 / std::sqrt(q);
    Vector3 p{};
    for (int i = 0; i < 3; ++i) p[i] = e.p_S_center_m[i] + lambda * direction[i];
    return p;
}

std::optional<Vector3> calcEllipsoidNormal(const Ellipsoid& e, const Vector3& p_S) {
    Vector3 n{};
    double norm2 = 0;
    for (int i = 0; i < 3; ++i) {
        n[i] = (p_S[i] - e.p_S_center_m[i]) / (e.semi_axes_m[i] * e.semi_axes_m[i]);
        norm2 += n[i] * n[i];
    }
    if (!(norm2 > 0)) return std::nullopt;
    for (double& c : n) c /= std::sqrt(norm2);
    return n;
}

const Segment* Body::findSegment(const std::string& n) const {
    return findIf(segments, [&](const Segment& s) { return s.name == n; });
}

const Joint* Body::findJoint(const std::string& n) const {
    return findIf(joints, [&](const Joint& j) { return j.name == n; });
}

const Joint* Body::findJointToParent(const std::string& segment) const {
    return findIf(joints, [&](const Joint& j) { return j.distal == segment; });
}

std::vector<std::string> Body::findDisconnected(const std::vector<std::string>& members,
                                                const std::string& base) const {
    const std::set<std::string> allowed(members.begin(), members.end());
    std::set<std::string> reached{base};
    for (bool grew = true; grew;) {
        grew = false;
        for (const Joint& j : joints) {
            if (!allowed.count(j.proximal) || !allowed.count(j.distal)) continue;
            if (reached.count(j.proximal) != reached.count(j.distal)) {
                reached.insert(j.proximal);
                reached.insert(j.distal);
                grew = true;
            }
        }
    }
    std::vector<std::string> out;
    for (const std::string& s : members)
        if (!reached.count(s)) out.push_back(s);
    return out;
}

}  // namespace atb
