#include "study/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

namespace atb::study {

namespace {

// The results finished by the workers and not yet delivered, and the first worker exception.
class ResultQueue {
public:
    void push(CaseResult&& r) {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_results.push_back(std::move(r));
        }
        m_ready.notify_one();
    }

    void fail(std::exception_ptr e) {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            if (!m_error) m_error = e;
        }
        m_ready.notify_one();
    }

    // Waits for results (at most `timeout` if positive) and takes them all; rethrows a worker's
    // exception.
    std::deque<CaseResult> take(std::chrono::milliseconds timeout) {
        std::unique_lock<std::mutex> lock(m_mutex);
        const auto ready = [this] { return !m_results.empty() || m_error; };
        if (timeout.count() > 0)
            m_ready.wait_for(lock, timeout, ready);
        else
            m_ready.wait(lock, ready);
        if (m_error) std::rethrow_exception(m_error);
        std::deque<CaseResult> out;
        out.swap(m_results);
        return out;
    }

private:
    std::mutex m_mutex;
    std::condition_variable m_ready;
    std::deque<CaseResult> m_results;
    std::exception_ptr m_error;
};

constexpr std::chrono::milliseconds kPollInterval{5};

}  // namespace

int getHardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

void runOnThreads(const std::vector<int>& indices, int threads,
                  const std::function<CaseResult(int)>& run,
                  const std::function<void(CaseResult&&)>& deliver,
                  const std::function<void()>& poll) {
    ResultQueue queue;
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    const auto work = [&] {
        try {
            for (std::size_t i; !stop && (i = next++) < indices.size();)
                queue.push(run(indices[i]));
        } catch (...) {
            queue.fail(std::current_exception());
        }
    };
    std::vector<std::thread> workers;
    const std::size_t count = std::min<std::size_t>(std::max(threads, 1), indices.size());
    for (std::size_t t = 0; t < count; ++t) workers.emplace_back(work);
    try {
        for (std::size_t delivered = 0; delivered < indices.size();) {
            for (CaseResult& r : queue.take(poll ? kPollInterval : std::chrono::milliseconds(0))) {
                deliver(std::move(r));
                ++delivered;
            }
            if (poll) poll();
        }
    } catch (...) {
        stop = true;
        for (std::thread& w : workers) w.join();
        throw;
    }
    for (std::thread& w : workers) w.join();
}

}  // namespace atb::study
