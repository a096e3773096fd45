#include "study/rank_group.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "study/case_result_codec.h"

#ifdef ATB_WITH_MPI
#include <mpi.h>
#endif

namespace atb::study {

#ifdef ATB_WITH_MPI

namespace {

constexpr int kResultTag = 1;

// Blocking MPI calls busy-wait (OpenMPI polls at full speed), taking a core from the worker
// threads of a rank that shares it; waiting ranks check back every millisecond instead.
constexpr std::chrono::milliseconds kIdlePoll{1};

void waitFor(MPI_Request& request) {
    for (int done = 0; MPI_Test(&request, &done, MPI_STATUS_IGNORE), !done;)
        std::this_thread::sleep_for(kIdlePoll);
}

// Launchers set these in every rank's environment (OpenMPI, MPICH/Hydra and PMIx ones).
bool isStartedByMpiLauncher() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
        if (std::getenv(name)) return true;
    return false;
}

CaseResult receiveFrom(const MPI_Status& probed) {
    int size = 0;
    MPI_Get_count(&probed, MPI_BYTE, &size);
    std::string bytes(static_cast<std::size_t>(size), '\0');
    MPI_Recv(bytes.data(), size, MPI_BYTE, probed.MPI_SOURCE, kResultTag, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    return decodeCaseResult(bytes);
}

}  // namespace

RankGroup::RankGroup() {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized && !isStartedByMpiLauncher()) return;
    if (!initialized) {
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
        m_initialized_mpi = true;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
    MPI_Comm local;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &local);
    MPI_Comm_size(local, &m_local_size);
    MPI_Comm_free(&local);
}

RankGroup::~RankGroup() {
    if (m_initialized_mpi) MPI_Finalize();
}

std::vector<int> RankGroup::broadcast(std::vector<int> values) const {
    if (m_size == 1) return values;
    const int count = broadcast(static_cast<int>(values.size()));
    values.resize(static_cast<std::size_t>(count));
    MPI_Request request;
    MPI_Ibcast(values.data(), count, MPI_INT, 0, MPI_COMM_WORLD, &request);
    waitFor(request);
    return values;
}

int RankGroup::broadcast(int value) const {
    if (m_size == 1) return value;
    MPI_Request request;
    MPI_Ibcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD, &request);
    waitFor(request);
    return value;
}

void RankGroup::sendResult(const CaseResult& result) const {
    const std::string bytes = encodeCaseResult(result);
    MPI_Request request;
    MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, kResultTag, MPI_COMM_WORLD,
              &request);
    waitFor(request);
}

std::optional<CaseResult> RankGroup::tryReceiveResult() const {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived) return std::nullopt;
    return receiveFrom(status);
}

CaseResult RankGroup::receiveResult() const {
    for (;;) {
        if (std::optional<CaseResult> r = tryReceiveResult()) return std::move(*r);
        std::this_thread::sleep_for(kIdlePoll);
    }
}

void RankGroup::abortAll(const std::string& message, int exit_code) const {
    std::fprintf(stderr, "atb (rank %d of %d): %s\n", m_rank, m_size, message.c_str());
    std::fflush(stderr);
    if (m_size > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
    std::exit(exit_code);
}

bool isMpiBuild() { return true; }

#else  // one process: nothing to send or receive

RankGroup::RankGroup() = default;
RankGroup::~RankGroup() = default;

std::vector<int> RankGroup::broadcast(std::vector<int> values) const { return values; }
int RankGroup::broadcast(int value) const { return value; }

void RankGroup::sendResult(const CaseResult&) const {
    throw std::logic_error("RankGroup::sendResult: no other ranks without ATB_WITH_MPI");
}

std::optional<CaseResult> RankGroup::tryReceiveResult() const { return std::nullopt; }

CaseResult RankGroup::receiveResult() const {
    throw std::logic_error("RankGroup::receiveResult: no other ranks without ATB_WITH_MPI");
}

void RankGroup::abortAll(const std::string& message, int exit_code) const {
    std::fprintf(stderr, "atb: %s\n", message.c_str());
    std::exit(exit_code);
}

bool isMpiBuild() { return false; }

#endif

}  // namespace atb::study
