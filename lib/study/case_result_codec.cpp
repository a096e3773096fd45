#include "study/case_result_codec.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace atb::study {

namespace {

template <typename T>
void put(std::string& out, const T& value) {
    out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

void putString(std::string& out, const std::string& s) {
    put<std::uint64_t>(out, s.size());
    out += s;
}

void putDoubles(std::string& out, const std::vector<double>& values) {
    put<std::uint64_t>(out, values.size());
    out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
}

class Reader {
public:
    explicit Reader(const std::string& bytes) : m_bytes(bytes) {}

    template <typename T>
    T get() {
        T value;
        std::memcpy(&value, take(sizeof value), sizeof value);
        return value;
    }

    std::string getString() {
        const auto size = get<std::uint64_t>();
        return std::string(take(size), size);
    }

    std::vector<double> getDoubles() {
        const auto count = get<std::uint64_t>();
        if (count > m_bytes.size() / sizeof(double))
            throw std::runtime_error("corrupt case result");
        std::vector<double> values(count);
        std::memcpy(values.data(), take(count * sizeof(double)), count * sizeof(double));
        return values;
    }

    bool atEnd() const { return m_offset == m_bytes.size(); }

private:
    const char* take(std::uint64_t size) {
        if (size > m_bytes.size() - m_offset) throw std::runtime_error("truncated case result");
        const char* p = m_bytes.data() + m_offset;
        m_offset += size;
        return p;
    }

    const std::string& m_bytes;
    std::size_t m_offset = 0;
};

}  // namespace

std::string encodeCaseResult(const CaseResult& r) {
    std::string out;
    put<std::int32_t>(out, r.index);
    put<std::int32_t>(out, static_cast<std::int32_t>(r.status));
    putString(out, r.error);
    putDoubles(out, r.metrics);
    put<double>(out, r.wall_s);
    put<std::uint64_t>(out, r.curve.columns.size());
    for (const std::string& c : r.curve.columns) putString(out, c);
    put<std::uint64_t>(out, r.curve.rows.size());
    for (const std::vector<double>& row : r.curve.rows) putDoubles(out, row);
    return out;
}

CaseResult decodeCaseResult(const std::string& bytes) {
    Reader in(bytes);
    CaseResult r;
    r.index = in.get<std::int32_t>();
    const auto status = in.get<std::int32_t>();
    if (status < 0 || status > static_cast<std::int32_t>(CaseStatus::Invalid))
        throw std::runtime_error("corrupt case result status");
    r.status = static_cast<CaseStatus>(status);
    r.error = in.getString();
    r.metrics = in.getDoubles();
    r.wall_s = in.get<double>();
    for (auto n = in.get<std::uint64_t>(); n > 0; --n) r.curve.columns.push_back(in.getString());
    for (auto n = in.get<std::uint64_t>(); n > 0; --n) r.curve.rows.push_back(in.getDoubles());
    if (!in.atEnd()) throw std::runtime_error("corrupt case result: trailing bytes");
    return r;
}

}  // namespace atb::study
