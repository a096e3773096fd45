#pragma once
// Progress of a study run: on a terminal one line, rewritten in place (cases done/total,
// failures, estimated time left); otherwise one line per finished case, for logs.

#include <chrono>
#include <cstdio>
#include <string>

#include "study/case_runner.h"
#include "study/study.h"

namespace atb::study {

class ProgressDisplay {
public:
    // `done` cases were finished by an earlier run; `out` null shows nothing.
    ProgressDisplay(int total, int done, std::FILE* out, bool terminal);

    void report(const StudyCase& c, const CaseResult& result);
    // Clears the terminal line.
    void finish();

private:
    std::string formatTimeLeft() const;

    int m_total;
    int m_done;
    int m_run = 0;
    int m_failures = 0;
    std::FILE* m_out;
    bool m_terminal;
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};

}  // namespace atb::study
