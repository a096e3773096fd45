#pragma once
// The keys of a run's geometry.json (docs/drawing.md): the file's own and those of its segments,
// joints, planes, belts and muscles. sim/geometry_writer.cpp writes the file with these and
// draw/drawing_case.cpp reads it with them, so a key is named here once. (The replay page's script,
// replay/replay_page_template.cpp, reads the same keys in JavaScript.)

#include <string>

namespace atb::io {

struct GeometryKeys {
    // The file's.
    std::string format;
    std::string version;
    std::string experiment;
    std::string units;
    std::string frames;
    std::string segments;
    std::string joints;
    std::string planes;
    std::string belts;
    std::string muscles;
    // Of its entries (a name and the segment that carries a thing are read alike everywhere).
    std::string name;
    std::string description;
    std::string segment;
    std::string point;
    std::string points;  // a belt's or an unbounded plane's
    std::string ellipsoid;
    std::string semi_axes;
    std::string center;
    std::string orientation;
    std::string type;
    std::string proximal;
    std::string distal;
    std::string center_in_proximal;
    std::string center_in_distal;
    std::string bounded;
    std::string corners;  // a bounded plane's
    std::string id;
    std::string group;
    std::string force_column;
    std::string path;
};

const GeometryKeys& getGeometryKeys();

}  // namespace atb::io
