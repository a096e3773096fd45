#include "study/csv_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "study/atomic_file.h"

namespace atb::study {

std::string formatCsvField(const std::string& field) {
    if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
    std::string out = "\"";
    for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string formatCsvLine(const std::vector<std::string>& fields) {
    std::string line;
    for (std::size_t i = 0; i < fields.size(); ++i)
        line += (i ? "," : "") + formatCsvField(fields[i]);
    return line + "\n";
}

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row;
    std::string field;
    bool quoted = false, any = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
                field += text[++i];
            else if (c == '"')
                quoted = false;
            else
                field += c;
        } else if (c == '"') {
            quoted = any = true;
        } else if (c == ',') {
            row.push_back(field);
            field.clear();
            any = true;
        } else if (c == '\n' || c == '\r') {
            if (any || !field.empty()) {
                row.push_back(field);
                rows.push_back(row);
            }
            row.clear();
            field.clear();
            any = false;
        } else {
            field += c;
            any = true;
        }
    }
    if (any || !field.empty()) {
        row.push_back(field);
        rows.push_back(row);
    }
    return rows;
}

std::string formatExactNumber(double value) {
    if (!std::isfinite(value)) return "";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", value);
    return buf;
}

std::map<std::string, std::vector<std::string>> readCsvColumns(const std::string& path) {
    const std::optional<std::string> text = readTextFile(path);
    std::map<std::string, std::vector<std::string>> columns;
    if (!text) return columns;
    const std::vector<std::vector<std::string>> rows = parseCsv(*text);
    if (rows.empty()) return columns;
    for (std::size_t r = 1; r < rows.size(); ++r)
        for (std::size_t c = 0; c < rows[0].size() && c < rows[r].size(); ++c)
            columns[rows[0][c]].push_back(rows[r][c]);
    for (const std::string& name : rows[0]) columns[name];  // headers of empty files too
    return columns;
}

std::vector<double> parseNumbers(const std::vector<std::string>& fields) {
    std::vector<double> out;
    for (const std::string& f : fields) {
        char* end = nullptr;
        const double value = std::strtod(f.c_str(), &end);
        out.push_back(f.empty() || *end != '\0' ? NAN : value);
    }
    return out;
}

}  // namespace atb::study
