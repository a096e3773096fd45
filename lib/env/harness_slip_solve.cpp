#include "env/harness_slip_solve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "env/belt_sliding.h"
#include "sim/dense_lu.h"

namespace atb::env {

using SimTK::Vec3;

namespace {

// ATB's step limit EPS(1): no move or transfer larger than this fraction of its spans. ATB
// measures a move against the point's coordinate in its segment and a transfer against the
// shorter span; the spans are the length scale here for both, so that the limit does not depend
// on where the segment's origin is.
constexpr double kStepFraction = 0.1;
// The difference quotients' step, relative to the unknown's length scale.
constexpr double kDifferenceStep = 1e-7;

// The points and the spans' reference lengths of one iterate.
struct Iterate {
    std::vector<Vec3> p_G;
    std::vector<double> reference;
};

// One unknown of the system: the move across (part 1) or the transfer along (part 2) at a point.
struct Unknown {
    std::size_t point;
    int part;
    double mu;
};

// The point's frame and the net pull of its spans f = T_next u_next + T_prev u_prev.
struct PointPull {
    std::optional<BeltPointFrame> frame;
    Vec3 f_G{0};
};

Vec3 calcOnSurface_G(const SlipSurface& e, const Vec3& p_G) {
    return e.p_G_center + e.R_GB * calcProjectionOnEllipsoid(e.semi_axes_m, Vec3(0),
                                                             ~e.R_GB * (p_G - e.p_G_center));
}

// The outward normal at an interior point: its surface's, its own, or the bisector of the belt's
// turn there (any direction normal to the belt where it runs straight).
Vec3 calcNormal_G(const HarnessSlipPoint& point, const Vec3& p_G, const Vec3& u_prev,
                  const Vec3& u_next) {
    if (const std::optional<SlipSurface>& e = point.surface)
        return e->R_GB *
               calcEllipsoidNormal(e->semi_axes_m, Vec3(0), ~e->R_GB * (p_G - e->p_G_center));
    if (point.n_G) return *point.n_G;
    const Vec3 bisector = -(u_prev + u_next);
    if (bisector.norm() > 1e-9) return bisector.normalize();
    return SimTK::UnitVec3(u_next).perp();
}

// The pull of interior point j from its two spans' unit vectors and tensions.
PointPull calcPull(const std::vector<HarnessSlipPoint>& points, const Iterate& x,
                   const SpanStrainTension& tension, std::size_t j) {
    Vec3 u[2] = {Vec3(0), Vec3(0)};
    double T[2];
    for (std::size_t k = j - 1, i = 0; k <= j; ++k, ++i) {
        const Vec3 d = x.p_G[k + 1] - x.p_G[k];
        const double length = d.norm();
        if (length > 0) u[i] = d / length;
        T[i] = tension(k, length / x.reference[k] - 1);  // ATB F.8: e_k = l_k/BB_k - 1
    }
    return {calcBeltPointFrame(-u[0], u[1], calcNormal_G(points[j], x.p_G[j], -u[0], u[1])),
            T[1] * u[1] - T[0] * u[0]};
}

std::vector<PointPull> calcPulls(const std::vector<HarnessSlipPoint>& points, const Iterate& x,
                                 const SpanStrainTension& tension) {
    std::vector<PointPull> pulls(points.size());
    for (std::size_t j = 1; j + 1 < points.size(); ++j) pulls[j] = calcPull(points, x, tension, j);
    return pulls;
}

// The part f . e_m of an unknown's pull.
double calcPart(const PointPull& pull, const Unknown& x) {
    return SimTK::dot(pull.f_G, x.part == 1 ? pull.frame->e1_G : pull.frame->e2_G);
}

// The excess |f . e_m| - mu |f . e3| of an unknown's part over its friction limit, with the sign
// of f . e_m taken as `sign` (its sign at the iteration's start); 0 where the frame is undefined.
double calcExcess(const PointPull& pull, const Unknown& x, double sign) {
    if (!pull.frame) return 0;
    return sign * calcPart(pull, x) - x.mu * std::abs(SimTK::dot(pull.f_G, pull.frame->e3_G));
}

// The iterate after steps z of the unknowns: a move along e1 (the iteration's directions),
// put back on the surface; a transfer from the span before the point into the one after it.
Iterate applySteps(const std::vector<HarnessSlipPoint>& points, Iterate x,
                   const std::vector<Unknown>& unknowns, const std::vector<Vec3>& e1_G,
                   const std::vector<double>& z) {
    for (std::size_t c = 0; c < unknowns.size(); ++c) {
        if (z[c] == 0) continue;
        const std::size_t j = unknowns[c].point;
        if (unknowns[c].part == 2) {
            x.reference[j] += z[c];
            x.reference[j - 1] -= z[c];
        } else {
            x.p_G[j] = calcOnSurface_G(*points[j].surface, x.p_G[j] + z[c] * e1_G[j]);
        }
    }
    return x;
}

// The excesses of the sliding unknowns (sign != 0) at the points from `first` to `last` at an
// iterate, 0 for the others.
std::vector<double> calcExcesses(const std::vector<HarnessSlipPoint>& points, const Iterate& x,
                                 const std::vector<Unknown>& unknowns,
                                 const std::vector<double>& sign, const SpanStrainTension& tension,
                                 std::size_t first, std::size_t last) {
    std::vector<PointPull> pulls(points.size());
    for (std::size_t j = std::max<std::size_t>(first, 1); j <= last && j + 1 < points.size(); ++j)
        pulls[j] = calcPull(points, x, tension, j);
    std::vector<double> excess(unknowns.size(), 0);
    for (std::size_t c = 0; c < unknowns.size(); ++c)
        if (sign[c] != 0 && unknowns[c].point >= first && unknowns[c].point <= last)
            excess[c] = calcExcess(pulls[unknowns[c].point], unknowns[c], sign[c]);
    return excess;
}

// The length an unknown's step is measured against: the shorter span at the point for a move,
// the shorter of its two spans' reference lengths for a transfer.
double calcStepScale(const Unknown& x, const Iterate& it) {
    const std::size_t j = x.point;
    if (x.part == 2) return std::min(it.reference[j - 1], it.reference[j]);
    return std::min((it.p_G[j] - it.p_G[j - 1]).norm(), (it.p_G[j + 1] - it.p_G[j]).norm());
}

std::vector<Unknown> makeUnknowns(const std::vector<HarnessSlipPoint>& points) {
    std::vector<Unknown> unknowns;
    for (std::size_t j = 0; j < points.size(); ++j) {
        const HarnessSlipPoint& p = points[j];
        const bool end = j == 0 || j + 1 == points.size();
        if (end && (p.mu_along || p.mu_across))
            throw std::invalid_argument("harness slip: an end point is an anchor and cannot slide");
        if (p.mu_across && !p.surface)
            throw std::invalid_argument("harness slip: a point sliding across needs a surface");
        if (p.mu_across) unknowns.push_back({j, 1, *p.mu_across});
        if (p.mu_along) unknowns.push_back({j, 2, *p.mu_along});
    }
    return unknowns;
}

// The iterate with point j's coordinate `coordinate` (0 across along e1, 1 the transfer, 2 along
// the normal e3) changed by h: the difference quotients' perturbation (a move is not put back on
// the surface; the frame at the moved point still turns with the surface's normal there).
Iterate perturb(Iterate x, std::size_t j, int coordinate, double h, const BeltPointFrame& frame) {
    if (coordinate == 1) {
        x.reference[j] += h;
        x.reference[j - 1] -= h;
    } else {
        x.p_G[j] += h * (coordinate == 0 ? frame.e1_G : frame.e3_G);
    }
    return x;
}

// The step length of the difference quotient of point j's coordinate.
double calcDifferenceStep(const Iterate& x, std::size_t j, int coordinate) {
    const Unknown u{j, coordinate == 1 ? 2 : 1, 0};
    return kDifferenceStep * calcStepScale(u, x);
}

// The linearised system of one iteration (header): a sliding unknown's row is its excess's
// gradient (difference quotients at the iterate), scaled as ATB's HSETC scales it, by the
// length of the gradient with respect to its own point's three coordinates, and with the
// identity added to the point's own unknowns (ATB's damping); a holding unknown's row keeps it
// where it is.
std::vector<double> calcSteps(const std::vector<HarnessSlipPoint>& points, const Iterate& x,
                              const std::vector<Unknown>& unknowns, const std::vector<double>& sign,
                              const std::vector<PointPull>& pulls,
                              const SpanStrainTension& tension) {
    const std::size_t n = unknowns.size();
    const std::vector<double> excess =
        calcExcesses(points, x, unknowns, sign, tension, 0, points.size());
    // d excess_r / d (coordinate of point j) for the sliding rows r at its neighbours and itself
    // (0 for the others, which it does not move).
    const auto calcDerivatives = [&](std::size_t j, int coordinate) {
        const double h = calcDifferenceStep(x, j, coordinate);
        if (!(h > 0)) return std::vector<double>(n, 0.0);  // a span of zero length: no gradient
        std::vector<double> d = calcExcesses(points, perturb(x, j, coordinate, h, *pulls[j].frame),
                                             unknowns, sign, tension, j - 1, j + 1);
        for (std::size_t r = 0; r < n; ++r)
            if (unknowns[r].point + 1 >= j && unknowns[r].point <= j + 1)
                d[r] = (d[r] - excess[r]) / h;
        return d;
    };
    std::vector<double> a(n * n, 0), rhs(n, 0);
    std::vector<double> gradient2(n, 0);  // |V|^2: own point's three coordinates
    for (std::size_t j = 1; j + 1 < points.size(); ++j) {
        if (!pulls[j].frame) continue;
        for (int coordinate = 0; coordinate < 3; ++coordinate) {
            const int part = coordinate == 1 ? 2 : 1;
            const auto column =
                std::find_if(unknowns.begin(), unknowns.end(), [&](const Unknown& u) {
                    return coordinate != 2 && u.point == j && u.part == part;
                });
            const std::vector<double> d = calcDerivatives(j, coordinate);
            for (std::size_t r = 0; r < n; ++r) {
                if (sign[r] == 0 || unknowns[r].point + 1 < j || unknowns[r].point > j + 1)
                    continue;
                if (unknowns[r].point == j) gradient2[r] += d[r] * d[r];
                if (column != unknowns.end()) a[r * n + (column - unknowns.begin())] = d[r];
            }
        }
    }
    for (std::size_t r = 0; r < n; ++r) {
        if (sign[r] == 0 || !(gradient2[r] > 0)) {
            std::fill(a.begin() + r * n, a.begin() + (r + 1) * n, 0.0);
            a[r * n + r] = 1;
            continue;
        }
        // ATB: the row -EV d r/dz + (own unknown) = EV r, EV = sign(-d r/dz_own)/|V|.
        const double ev = (a[r * n + r] > 0 ? -1 : 1) / std::sqrt(gradient2[r]);
        for (std::size_t c = 0; c < n; ++c) a[r * n + c] *= -ev;
        a[r * n + r] += 1;
        rhs[r] = ev * excess[r];
    }
    sim::DenseLU lu;
    lu.factor(static_cast<int>(n), a);
    lu.solve(rhs);
    return rhs;
}

}  // namespace

HarnessSlip calcHarnessSlip(const HarnessSlipParams& params,
                            const std::vector<HarnessSlipPoint>& points,
                            const SpanStrainTension& tension, std::vector<double> reference_m) {
    if (points.size() < 2 || reference_m.size() + 1 != points.size())
        throw std::invalid_argument("harness slip: needs two points or more and one span fewer");
    const std::vector<Unknown> unknowns = makeUnknowns(points);
    const std::size_t n = unknowns.size();
    Iterate x{{}, std::move(reference_m)};
    for (const HarnessSlipPoint& p : points) x.p_G.push_back(p.p_G);
    int iterations = 0;
    for (; iterations < params.max_iterations; ++iterations) {
        // The parts sliding at this iterate, with the signs of their pulls (0: holding).
        const std::vector<PointPull> pulls = calcPulls(points, x, tension);
        std::vector<double> sign(n, 0);
        std::vector<Vec3> e1_G(points.size(), Vec3(0));
        for (std::size_t c = 0; c < n; ++c) {
            const PointPull& pull = pulls[unknowns[c].point];
            if (!pull.frame) continue;
            e1_G[unknowns[c].point] = pull.frame->e1_G;
            const double s = calcPart(pull, unknowns[c]) < 0 ? -1 : 1;
            if (calcExcess(pull, unknowns[c], s) > 0) sign[c] = s;
        }
        if (std::all_of(sign.begin(), sign.end(), [](double s) { return s == 0; })) break;
        std::vector<double> dz = calcSteps(points, x, unknowns, sign, pulls, tension);
        double relative = 0;
        for (std::size_t c = 0; c < n; ++c)
            relative = std::max(relative, std::abs(dz[c]) / calcStepScale(unknowns[c], x));
        const double scale = relative > kStepFraction ? kStepFraction / relative : 1;
        double largest = 0;
        for (std::size_t c = 0; c < n; ++c) {
            dz[c] *= scale;
            largest = std::max(largest, std::abs(dz[c]));
        }
        x = applySteps(points, std::move(x), unknowns, e1_G, dz);
        if (largest < params.tolerance_m) {
            ++iterations;
            break;
        }
    }
    return {x.p_G, x.reference, iterations};
}

}  // namespace atb::env
