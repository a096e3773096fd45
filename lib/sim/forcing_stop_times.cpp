#include "sim/forcing_stop_times.h"

#include "env/function_corners.h"

namespace atb::sim {

std::vector<double> calcCornerTimes(const Function1D& f, double until_s) {
    std::vector<double> inside;
    for (double t : env::calcFunctionCorners(f))
        if (t > 0 && t < until_s) inside.push_back(t);
    return inside;
}

std::vector<double> calcForcingStopTimes(const Environment& environment, double until_s) {
    if (!environment.pulse) return {};
    return calcCornerTimes(environment.pulse->acceleration.function, until_s);
}

}  // namespace atb::sim
