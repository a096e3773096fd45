// lib/study over MPI (built with -DATB_WITH_MPI=ON only): `mpirun -n 2 atb sweep` writes the same
// summary.csv, byte for byte, as the threads of one process.

#ifdef ATB_WITH_MPI

#include <gtest/gtest.h>

#include "atb_test_paths.h"

#include <cstdlib>
#include <string>

#include "study/atomic_file.h"
#include "support/temp_folder.h"

namespace {

using atb::testing::TempFolder;

const std::string kEccentric =
    std::string(ATB_SOURCE_DIR) + "/experiments/elbow_eccentric_60lb.yaml";

// 2 x 3 cases of 50 ms, one of them invalid (FMU 150 %), so that failures travel too.
const std::string kStudy = "name: mpi_grid\nbase: " + kEccentric + R"(
set: {simulation.duration: 0.05 s, muscle_parameters.all.start_recruited: false}
design:
  kind: grid
  factors:
    - {parameter: rectim, values: [0.02 s, 0.04 s]}
    - {parameter: fmu, values: [70, 150, 100]}
)";

int runShell(const std::string& command) {
    const int status = std::system((command + " > /dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Verify two ranks give the threaded summary, and each exits 1 for the invalid case.
TEST(StudyMpi, TwoRanksWriteTheThreadedSummary) {
    const TempFolder folder;
    const std::string study = folder.write("mpi_grid.yaml", kStudy);
    const std::string atb = std::string(ATB_EXECUTABLE) + " sweep " + study + " --quiet -o ";
    EXPECT_EQ(runShell(atb + folder.path("threads") + " -j 2"), 1);
    // OpenMPI refuses to run as root without both the flag and these variables in CI containers.
    const std::string mpirun =
        std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ") + ATB_MPIEXEC +
        " --allow-run-as-root --oversubscribe -n 2 ";
    EXPECT_EQ(runShell(mpirun + atb + folder.path("ranks") + " -j 1"), 1);
    const auto threads = atb::study::readTextFile(folder.path("threads/mpi_grid/summary.csv"));
    const auto ranks = atb::study::readTextFile(folder.path("ranks/mpi_grid/summary.csv"));
    ASSERT_TRUE(threads && ranks);
    EXPECT_EQ(std::count(threads->begin(), threads->end(), '\n'), 7);
    EXPECT_EQ(*threads, *ranks);
}

}  // namespace

#endif  // ATB_WITH_MPI
