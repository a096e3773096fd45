#include "io/geometry_schema.h"

namespace atb::io {

const GeometryKeys& getGeometryKeys() {
    static const GeometryKeys keys{"format",
                                   "version",
                                   "experiment",
                                   "units",
                                   "frames",
                                   "segments",
                                   "joints",
                                   "planes",
                                   "belts",
                                   "muscles",
                                   "name",
                                   "description",
                                   "segment",
                                   "point",
                                   "points",
                                   "ellipsoid",
                                   "semi_axes",
                                   "center",
                                   "orientation",
                                   "type",
                                   "proximal",
                                   "distal",
                                   "center_in_proximal",
                                   "center_in_distal",
                                   "bounded",
                                   "corners",
                                   "id",
                                   "group",
                                   "force_column",
                                   "path"};
    return keys;
}

}  // namespace atb::io
