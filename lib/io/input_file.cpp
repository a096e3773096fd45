#include "io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "io/input_error.h"

namespace atb::io {

namespace {

// Closes the descriptor on every way out.
class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : m_fd(fd) {}
    ~FileDescriptor() {
        if (m_fd >= 0) ::close(m_fd);
    }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    int get() const { return m_fd; }

private:
    int m_fd;
};

const char* describeFileType(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

[[noreturn]] void failTooLarge(const std::string& path, std::uint64_t bytes) {
    throw InputError(path + ": " + std::to_string(bytes) + " bytes or more, over the " +
                     kMaxInputFileText + " limit for input files");
}

}  // namespace

std::string readInputFile(const std::string& path, const std::string& what) {
    // O_NONBLOCK: opening a FIFO must not wait for a writer; it has no effect on regular files.
    const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
    if (fd.get() < 0) throw InputError(path + ": cannot open " + what + " (missing or unreadable)");
    struct stat info {};
    if (::fstat(fd.get(), &info) != 0)
        throw InputError(path + ": cannot open " + what + " (missing or unreadable)");
    if (!S_ISREG(info.st_mode))
        throw InputError(path + ": " + describeFileType(info.st_mode) +
                         ", not a regular file; input files must be regular files");
    const auto size = static_cast<std::uint64_t>(info.st_size);
    if (size > kMaxInputFileBytes) failTooLarge(path, size);
    // Read at most one byte past the limit, so that a file that grows meanwhile stays bounded.
    std::string text(static_cast<std::size_t>(size), '\0');
    std::size_t used = 0;
    for (;;) {
        if (used == text.size()) {
            if (used > kMaxInputFileBytes) failTooLarge(path, used);
            text.resize(std::min<std::size_t>(used + 4096, kMaxInputFileBytes + 1));
        }
        const ssize_t got = ::read(fd.get(), &text[used], text.size() - used);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) throw InputError(path + ": cannot read " + what);
        if (got == 0) break;
        used += static_cast<std::size_t>(got);
    }
    text.resize(used);
    return text;
}

}  // namespace atb::io
