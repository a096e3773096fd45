#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace atb::io {

// Writes a header line and rows of numbers (%.9g; non-finite values as empty fields).
void writeCsv(std::ostream& out, const std::vector<std::string>& columns,
              const std::vector<std::vector<double>>& rows);

}  // namespace atb::io
