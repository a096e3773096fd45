#pragma once
// The processes that share one study: the MPI ranks when atb is built with ATB_WITH_MPI and
// started by an MPI launcher (mpirun), otherwise this process alone. Only the thread that
// created it may call it (MPI_THREAD_FUNNELED). One per process: MPI can be initialised once.

#include <optional>
#include <string>
#include <vector>

#include "study/case_runner.h"

namespace atb::study {

class RankGroup {
public:
    RankGroup();
    ~RankGroup();
    RankGroup(const RankGroup&) = delete;
    RankGroup& operator=(const RankGroup&) = delete;

    int getRank() const { return m_rank; }
    int getSize() const { return m_size; }
    bool isRoot() const { return m_rank == 0; }
    // Ranks on this machine, to share its cores between them.
    int getLocalSize() const { return m_local_size; }

    // Rank 0's values, on every rank.
    std::vector<int> broadcast(std::vector<int> values) const;
    int broadcast(int value) const;

    // From a rank other than 0 to rank 0.
    void sendResult(const CaseResult& result) const;
    // On rank 0: a result sent by another rank, if one has arrived / waiting for one.
    std::optional<CaseResult> tryReceiveResult() const;
    CaseResult receiveResult() const;

    // Prints the message and ends every rank (an error on one rank would leave the others
    // waiting for it).
    [[noreturn]] void abortAll(const std::string& message, int exit_code) const;

private:
    int m_rank = 0;
    int m_size = 1;
    int m_local_size = 1;
    bool m_initialized_mpi = false;
};

// Whether this build can use MPI (ATB_WITH_MPI).
bool isMpiBuild();

}  // namespace atb::study
