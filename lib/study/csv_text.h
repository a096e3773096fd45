#pragma once
// CSV with text fields (RFC 4180 quoting), for summary.csv, whose error messages may hold commas
// and quotes, and for reading back the numeric curves.

#include <map>
#include <string>
#include <vector>

namespace atb::study {

// The field, quoted if it holds a comma, quote or line break.
std::string formatCsvField(const std::string& field);
std::string formatCsvLine(const std::vector<std::string>& fields);  // with '\n'

// Rows of fields; quoted fields may span lines. Empty lines are skipped.
std::vector<std::vector<std::string>> parseCsv(const std::string& text);

// %.17g: enough digits that the text reads back as the same double, so equal text means
// equal bits; "" for NaN and infinities.
std::string formatExactNumber(double value);

// The columns of a CSV file by header name, as text; none if the file is missing.
std::map<std::string, std::vector<std::string>> readCsvColumns(const std::string& path);

// The fields as numbers; empty (the writer's NaN) or unreadable fields become NaN.
std::vector<double> parseNumbers(const std::vector<std::string>& fields);

}  // namespace atb::study
