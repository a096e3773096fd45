#include "io/csv_writer.h"

#include <cmath>
#include <cstdio>

namespace atb::io {

void writeCsv(std::ostream& out, const std::vector<std::string>& columns,
              const std::vector<std::vector<double>>& rows) {
    for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
    out << '\n';
    char buf[32];
    for (const std::vector<double>& row : rows) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            if (i) out << ',';
            if (std::isfinite(row[i])) {
                std::snprintf(buf, sizeof buf, "%.9g", row[i]);
                out << buf;
            }
        }
        out << '\n';
    }
}

}  // namespace atb::io
