#pragma once
// A CSV file of a result folder read back for plotting: a header of column names, then rows;
// leading '#' lines are its title (atb curves writes one). Fields that are not numbers (a
// summary's status and error, an empty metric) read as NaN in `values` and stay in `text`.

#include <string>
#include <vector>

namespace atb::plot {

struct ResultTable {
    std::string title;  // the '#' lines without '#', joined
    std::vector<std::string> columns;
    std::vector<std::vector<double>> values;     // per column, one value per row
    std::vector<std::vector<std::string>> text;  // per row, the fields as written

    int findColumn(const std::string& name) const;  // -1 if absent
    bool hasColumn(const std::string& name) const { return findColumn(name) >= 0; }
    // Throws std::out_of_range naming the column if it is absent.
    const std::vector<double>& getValues(const std::string& name) const;
    std::size_t getRowCount() const { return text.size(); }
};

ResultTable parseResultTable(const std::string& csv_text);

// Throws InputError naming the file if it cannot be read or has no header.
ResultTable readResultTable(const std::string& path);

}  // namespace atb::plot
