#include "study/progress_display.h"

#include <cmath>

namespace atb::study {

ProgressDisplay::ProgressDisplay(int total, int done, std::FILE* out, bool terminal)
    : m_total(total), m_done(done), m_out(out), m_terminal(terminal) {}

void ProgressDisplay::report(const StudyCase& c, const CaseResult& r) {
    ++m_done;
    ++m_run;
    if (r.status != CaseStatus::Completed) ++m_failures;
    if (!m_out) return;
    if (m_terminal) {
        // A failure keeps its own line above the progress line, which then continues.
        if (!r.error.empty())
            std::fprintf(m_out, "\r\033[K  %s %s: %s\n", c.id.c_str(),
                         getStatusName(r.status).c_str(), r.error.c_str());
        std::fprintf(m_out, "\r\033[K  %d/%d cases done, %d failed, %s left", m_done, m_total,
                     m_failures, formatTimeLeft().c_str());
    } else {
        std::fprintf(m_out, "[%d/%d] %s %s (%.2f s)%s%s\n", m_done, m_total, c.id.c_str(),
                     getStatusName(r.status).c_str(), r.wall_s, r.error.empty() ? "" : ": ",
                     r.error.c_str());
    }
    std::fflush(m_out);
}

void ProgressDisplay::finish() {
    if (m_out && m_terminal) std::fputs("\r\033[K", m_out);
}

// From this run's pace so far (cases finished earlier took no time now).
std::string ProgressDisplay::formatTimeLeft() const {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    const long seconds = std::lround(elapsed / m_run * (m_total - m_done));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%ld:%02ld", seconds / 60, seconds % 60);
    return buf;
}

}  // namespace atb::study
