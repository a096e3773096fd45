#pragma once
// An exclusive lock on one result name in an output folder, held for the life of the object:
// an advisory flock(2) on "<parent>/.<name>.lock", so that two atb processes writing the same
// result cannot replace each other's folder. The second one fails at once (it does not wait)
// with ResultBusyError. The lock file stays (an empty file; removing it would let a third
// process lock a different file of the same name); the kernel frees the lock when the process
// ends, however it ends.

#include <stdexcept>
#include <string>

namespace atb::io {

// Another process holds the lock: the run is not done (exit code 1).
class ResultBusyError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class ResultLock {
public:
    // Throws ResultBusyError if another process holds the lock, InputError if the lock file
    // cannot be made (the output folder is not usable).
    ResultLock(const std::string& parent, const std::string& name);
    ~ResultLock();
    ResultLock(const ResultLock&) = delete;
    ResultLock& operator=(const ResultLock&) = delete;

private:
    int m_fd = -1;
};

}  // namespace atb::io
