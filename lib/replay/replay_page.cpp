#include "replay/replay_page.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "io/experiment_schema.h"
#include "io/metric_schema.h"

namespace atb::replay {

namespace {

std::string encodeBase64(const std::string& bytes) {
    static const char* kAlphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        unsigned v = 0;
        for (std::size_t k = 0; k < 3; ++k)
            v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k)
            out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

std::string makeImportMap(const ThreeAssets& three) {
    const std::string prefix = "data:text/javascript;base64,";
    return "{\"imports\": {\"three\": \"" + prefix + encodeBase64(three.three_module_js) +
           "\", \"three/addons/controls/OrbitControls.js\": \"" + prefix +
           encodeBase64(three.orbit_controls_js) + "\"}}";
}

// Column names and ids are plain identifiers; quotes and backslashes are escaped all the same.
std::string quote(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

class NumberWriter {
public:
    explicit NumberWriter(std::ostringstream& out) : m_out(out) {}
    // The column's values over all rows, %.6g (null where not finite).
    void writeColumn(const sim::TimeSeries& table, int column) {
        m_out << '[';
        for (std::size_t r = 0; r < table.rows.size(); ++r)
            writeNumber(r ? "," : "", table.rows[r][column]);
        m_out << ']';
    }
    // `width` consecutive columns from `first`, row after row, in one flat array.
    void writeColumns(const sim::TimeSeries& table, int first, int width) {
        m_out << '[';
        for (std::size_t r = 0; r < table.rows.size(); ++r)
            for (int k = 0; k < width; ++k)
                writeNumber(r || k ? "," : "", table.rows[r][first + k]);
        m_out << ']';
    }

private:
    void writeNumber(const char* separator, double v) {
        char text[32];
        if (std::isfinite(v))
            std::snprintf(text, sizeof text, "%s%.6g", separator, v);
        else
            std::snprintf(text, sizeof text, "%snull", separator);
        m_out << text;
    }
    std::ostringstream& m_out;
};

void writeCase(std::ostringstream& out, const draw::DrawingCase& c,
               const std::vector<std::string>& metrics) {
    NumberWriter numbers(out);
    const std::string poses_file = c.folder + "/poses.csv",
                      series_file = c.folder + "/timeseries.csv";
    out << "{\"name\":" << quote(c.geometry.experiment) << ",\"geometry\":" << c.geometry_json
        << ",\"times\":";
    numbers.writeColumn(c.poses, 0);
    out << ",\"segments\":{";
    for (std::size_t i = 0; i < c.geometry.segments.size(); ++i) {
        const std::string& name = c.geometry.segments[i].name;
        out << (i ? "," : "") << quote(name) << ":";
        numbers.writeColumns(c.poses, draw::findColumn(c.poses, "seg." + name + ".x", poses_file),
                             7);
    }
    out << "},\"belts\":{";
    for (std::size_t i = 0; i < c.geometry.belts.size(); ++i) {
        const draw::BeltShape& b = c.geometry.belts[i];
        out << (i ? "," : "") << quote(b.name) << ":[";
        for (std::size_t k = 0; k < b.points.size(); ++k) {
            out << (k ? "," : "");  // per point: on_path and force, row after row
            numbers.writeColumns(
                c.poses,
                draw::findColumn(c.poses, "belt." + b.name + ".p" + std::to_string(k) + ".on_path",
                                 poses_file),
                2);
        }
        out << "]";
    }
    out << "},\"muscles\":{";
    for (std::size_t i = 0; i < c.geometry.muscles.size(); ++i) {
        const draw::MuscleShape& m = c.geometry.muscles[i];
        out << (i ? "," : "") << quote(m.id) << ":";
        numbers.writeColumn(c.series, draw::findColumn(c.series, m.force_column, series_file));
    }
    out << "},\"metrics\":{";
    bool first = true;
    for (const std::string& column : metrics) {
        const int index = c.series.findColumn(column);
        if (index < 0) continue;  // e.g. a muscle column the control does not have
        out << (first ? "" : ",") << quote(column) << ":";
        numbers.writeColumn(c.series, index);
        first = false;
    }
    out << "}}";
}

std::string makeData(const ReplayContent& content, const ThreeAssets& three) {
    std::ostringstream out;
    out << "{\"three_version\":" << quote(three.version) << ",\"metric_columns\":[";
    for (std::size_t i = 0; i < content.metric_columns.size(); ++i)
        out << (i ? "," : "") << quote(content.metric_columns[i]);
    out << "],\"cases\":[";
    for (std::size_t i = 0; i < content.cases.size(); ++i) {
        if (i) out << ",";
        writeCase(out, content.cases[i], content.metric_columns);
    }
    out << "]}";
    std::string data = out.str();
    // "</" would end the script element; "<\/" is the same JSON.
    for (std::size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at + 3))
        data.insert(at + 1, "\\");
    return data;
}

std::string escapeHtml(const std::string& text) {
    std::string out;
    for (char c : text)
        out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
    return out;
}

void replace(std::string& text, const std::string& key, const std::string& value) {
    const std::size_t at = text.find(key);
    if (at != std::string::npos) text.replace(at, key.size(), value);
}

}  // namespace

std::vector<std::string> findMetricColumns(const draw::DrawingCase& c) {
    std::vector<std::string> columns;
    const std::filesystem::path resolved =
        std::filesystem::path(c.folder) / "experiment.resolved.yaml";
    try {
        const std::string& quantity =
            io::getMemberKey(io::getMetricFields(), &MetricSpec::quantity);
        YAML::Node resolvedYaml = YAML::LoadFile(resolved.string());
        for (const YAML::Node& m : resolvedYaml[io::getExperimentKeys().metrics]) {
            const std::string q = m[quantity] ? m[quantity].as<std::string>() : "";
            if (c.series.findColumn(q) >= 0 &&
                std::find(columns.begin(), columns.end(), q) == columns.end())
                columns.push_back(q);
        }
    } catch (const YAML::Exception&) {
        columns.clear();  // no readable resolved file: fall back to the first column
    }
    if (columns.empty() && c.series.columns.size() > 1) columns.push_back(c.series.columns[1]);
    return columns;
}

std::string makeReplayPage(const ReplayContent& content, const ThreeAssets& three) {
    std::string page = kReplayPageTemplate;
    replace(page, "@TITLE@", escapeHtml(content.cases.at(0).geometry.experiment));
    replace(page, "@IMPORTMAP@", makeImportMap(three));
    replace(page, "@DATA@", makeData(content, three));
    return page;
}

}  // namespace atb::replay
