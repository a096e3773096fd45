#include "draw/drawing_case.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/geometry_schema.h"
#include "model/input_error.h"
#include "study/csv_text.h"

namespace atb::draw {

namespace fs = std::filesystem;
using SimTK::Vec3;

namespace {

const char* kOldFolderHint =
    ": the folder was written by an atb without drawing data (geometry.json, poses.csv); run the "
    "experiment again to draw it";

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + " is missing" + kOldFolderHint);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

sim::TimeSeries readTable(const fs::path& path) {
    const std::vector<std::vector<std::string>> rows = study::parseCsv(readFile(path));
    if (rows.empty()) throw InputError(path.string() + ": empty file");
    sim::TimeSeries table{rows[0], {}};
    for (std::size_t r = 1; r < rows.size(); ++r) {
        if (rows[r].size() != table.columns.size())
            throw InputError(path.string() + ": line " + std::to_string(r + 1) + " has " +
                             std::to_string(rows[r].size()) + " fields, the header " +
                             std::to_string(table.columns.size()));
        std::vector<double> row;
        for (const std::string& field : rows[r]) {
            char* end = nullptr;
            row.push_back(field.empty() ? NAN : std::strtod(field.c_str(), &end));
            if (!field.empty() && *end != '\0')
                throw InputError(path.string() + ": line " + std::to_string(r + 1) + ": '" + field +
                                 "' is not a number");
        }
        table.rows.push_back(std::move(row));
    }
    return table;
}

Vec3 readVec3(const YAML::Node& node) {
    return Vec3(node[0].as<double>(), node[1].as<double>(), node[2].as<double>());
}

std::vector<FixedPoint> readPoints(const YAML::Node& node) {
    const io::GeometryKeys& k = io::getGeometryKeys();
    std::vector<FixedPoint> points;
    for (const YAML::Node& p : node)
        points.push_back({p[k.segment].as<std::string>(), readVec3(p[k.point])});
    return points;
}

SegmentShape readSegment(const YAML::Node& node) {
    const io::GeometryKeys& k = io::getGeometryKeys();
    const YAML::Node e = node[k.ellipsoid];
    const YAML::Node q = e[k.orientation];
    const SimTK::Quaternion q_SE(q[0].as<double>(), q[1].as<double>(), q[2].as<double>(),
                                 q[3].as<double>());
    return {node[k.name].as<std::string>(), readVec3(e[k.semi_axes]), readVec3(e[k.center]),
            SimTK::Rotation(q_SE)};
}

PlaneShape readPlane(const YAML::Node& node) {
    const io::GeometryKeys& k = io::getGeometryKeys();
    PlaneShape plane{node[k.name].as<std::string>(),
                     node[k.segment].as<std::string>(),
                     node[k.bounded].as<bool>(),
                     {}};
    for (const YAML::Node& p : node[plane.bounded ? k.corners : k.points])
        plane.points_S.push_back(readVec3(p));
    return plane;
}

Geometry parseGeometry(const std::string& text) {
    const io::GeometryKeys& k = io::getGeometryKeys();
    const YAML::Node root = YAML::Load(text);
    Geometry g;
    g.experiment = root[k.experiment].as<std::string>();
    for (const YAML::Node& s : root[k.segments]) g.segments.push_back(readSegment(s));
    for (const YAML::Node& p : root[k.planes]) g.planes.push_back(readPlane(p));
    for (const YAML::Node& b : root[k.belts])
        g.belts.push_back({b[k.name].as<std::string>(), readPoints(b[k.points])});
    for (const YAML::Node& m : root[k.muscles])
        g.muscles.push_back({m[k.id].as<std::string>(), m[k.force_column].as<std::string>(),
                             readPoints(m[k.path])});
    return g;
}

}  // namespace

DrawingCase readDrawingCase(const std::string& folder) {
    const fs::path dir(folder);
    if (!fs::is_directory(dir)) throw InputError(folder + ": not a result folder");
    DrawingCase c;
    c.folder = folder;
    c.geometry_json = readFile(dir / "geometry.json");
    try {
        c.geometry = parseGeometry(c.geometry_json);
    } catch (const YAML::Exception& e) {
        throw InputError((dir / "geometry.json").string() + ": not the drawing geometry (" +
                         e.what() + ")");
    }
    c.poses = readTable(dir / "poses.csv");
    if (c.poses.rows.empty()) throw InputError(folder + ": the run has no output rows to draw");
    c.series = readTable(dir / "timeseries.csv");
    if (c.poses.rows.size() != c.series.rows.size())
        throw InputError(folder + ": poses.csv and timeseries.csv have different numbers of rows");
    return c;
}

std::vector<DrawingCase> readResultFolder(const std::string& folder) {
    std::vector<DrawingCase> cases{readDrawingCase(folder)};
    const fs::path control = fs::path(folder) / "control";
    if (fs::is_directory(control)) cases.push_back(readDrawingCase(control.string()));
    return cases;
}

std::size_t findRow(const sim::TimeSeries& series, double time_s) {
    if (series.rows.empty()) throw InputError("the run has no output rows");
    std::size_t best = 0;
    for (std::size_t r = 1; r < series.rows.size(); ++r)
        if (std::abs(series.rows[r][0] - time_s) < std::abs(series.rows[best][0] - time_s))
            best = r;
    const double interval = series.rows.size() > 1 ? series.rows[1][0] - series.rows[0][0] : 0;
    if (std::abs(series.rows[best][0] - time_s) > 0.5 * interval + 1e-9) {
        std::ostringstream m;
        m << "time " << time_s * 1000 << " ms is outside the run (" << series.rows.front()[0] * 1000
          << " to " << series.rows.back()[0] * 1000 << " ms)";
        throw InputError(m.str());
    }
    return best;
}

int findColumn(const sim::TimeSeries& series, const std::string& column, const std::string& file) {
    const int index = series.findColumn(column);
    if (index < 0) throw InputError(file + " has no column " + column);
    return index;
}

}  // namespace atb::draw
