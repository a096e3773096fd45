#pragma once
// Shared by the tests that run a whole experiment and read its time series.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/model_system.h"
#include "sim/simulation.h"

namespace atb::testing {

// Runs the experiment to the end; it must complete with more than ten rows.
inline sim::SimulationResult runToTheEnd(const Experiment& e) {
    sim::SimulationResult r = sim::runSimulation(sim::ModelSystem(e));
    EXPECT_TRUE(r.completed) << r.error;
    EXPECT_GT(r.series.rows.size(), 10u);
    return r;
}

// The value of `column` in `row`; NaN (and a failure) if there is no such column.
inline double getValue(const sim::SimulationResult& r, std::size_t row, const std::string& column) {
    const int k = r.series.findColumn(column);
    EXPECT_GE(k, 0) << column;
    return k < 0 ? NAN : r.series.rows[row][k];
}

}  // namespace atb::testing
