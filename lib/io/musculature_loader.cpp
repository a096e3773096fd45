#include "io/musculature_loader.h"

#include <algorithm>
#include <map>
#include <set>

#include "io/did_you_mean.h"
#include "io/enum_parse.h"
#include "io/experiment_schema.h"
#include "io/input_error.h"
#include "io/muscle_parameter_schema.h"
#include "io/muscle_schema.h"
#include "io/quantity.h"

namespace atb::io {

namespace {

// A published alternative for one muscle (named in the muscle files' `corrections:`), chosen by
// name.
struct Correction {
    std::string name;
    std::map<MusclePathField::Place, PathPoint> ends;  // the origin or insertion it replaces
    std::optional<double> fscale_N;
};

struct FileMuscle {
    MuscleSpec spec;  // as published, without side
    std::vector<Correction> corrections;
    YamlNode node;
};

// A number in the muscle file's unit (`factor` to SI), or a quantity with its own unit; without
// a file unit (an experiment's muscle_parameters) the rule of parseQuantity.
double parseInFileUnit(const YamlNode& node, std::optional<double> factor, Dimension d) {
    const std::string text = node.asString();
    if (factor && text.find(' ') == std::string::npos) return node.asDouble() * *factor;
    return parseQuantity(node, d);
}

PathPoint parsePoint(const YamlNode& node, const Body& body, double length_unit_m) {
    const PathPointKeys& keys = getPathPointKeys();
    node.checkKeys({keys.segment, keys.position});
    PathPoint p;
    const YamlNode segment = node.at(keys.segment);
    p.segment = segment.asString();
    if (p.segment != "ground" && !body.findSegment(p.segment)) {
        std::vector<std::string> names{"ground"};
        for (const Segment& s : body.segments) names.push_back(s.name);
        segment.fail("unknown segment" + didYouMean(p.segment, names));
    }
    const Vector3 v = node.at(keys.position).asVector3();
    p.p_S_m = {v[0] * length_unit_m, v[1] * length_unit_m, v[2] * length_unit_m};
    return p;
}

// The path's points in order: the origin, the via points given and the insertion.
std::vector<PathPoint> parsePath(const YamlNode& node, const Body& body, double length_unit_m) {
    std::vector<PathPoint> path;
    for (const MusclePathField& f : getMusclePathFields()) {
        if (f.place != MusclePathField::Place::Via)
            path.push_back(parsePoint(node.at(f.key), body, length_unit_m));
        else if (auto via = node.find(f.key))
            for (const YamlNode& p : via->elements())
                path.push_back(parsePoint(p, body, length_unit_m));
    }
    return path;
}

double parseForce(const YamlNode& node, const UnitSystem& u) {
    const MuscleForceField& f = getMuscleForceField();
    return node.asDoubleIn(f.lo, f.hi) * u.force_N;
}

Correction parseCorrection(const YamlNode& node, const Body& body, const UnitSystem& u) {
    const CorrectionKeys& names = getCorrectionKeys();
    std::vector<std::string> keys{names.name, names.reason, getMuscleForceField().key};
    for (const MusclePathField& f : getMusclePathFields())
        if (f.place != MusclePathField::Place::Via) keys.push_back(f.key);
    node.checkKeys(keys);
    Correction c;
    c.name = node.at(names.name).asString();
    node.at(names.reason).asString();
    for (const MusclePathField& f : getMusclePathFields())
        if (auto p = node.find(f.key); p && f.place != MusclePathField::Place::Via)
            c.ends[f.place] = parsePoint(*p, body, u.length_m);
    if (auto f = node.find(getMuscleForceField().key)) c.fscale_N = parseForce(*f, u);
    return c;
}

std::vector<std::string> getFileMuscleKeys() {
    std::vector<std::string> keys = getFieldKeys(getMuscleLabelFields());
    keys.push_back(getMuscleForceField().key);
    for (const MusclePathField& f : getMusclePathFields()) keys.push_back(f.key);
    keys.push_back(getCorrectionKeys().list);
    for (const std::string& k : getMuscleParameterKeys()) keys.push_back(k);
    return keys;
}

FileMuscle parseFileMuscle(const YamlNode& node, const Body& body, const UnitSystem& u,
                           const MuscleSpec& defaults) {
    node.checkKeys(getFileMuscleKeys());
    FileMuscle m{defaults, {}, node};
    parseLabels(node, getMuscleLabelFields(), m.spec);
    const MuscleForceField& force = getMuscleForceField();
    m.spec.*force.member = parseForce(node.at(force.key), u);
    m.spec.path = parsePath(node, body, u.length_m);
    parseMuscleParameters(node, m.spec, &u);
    if (auto cs = node.find(getCorrectionKeys().list))
        for (const YamlNode& c : cs->elements())
            m.corrections.push_back(parseCorrection(c, body, u));
    return m;
}

Side parseSide(const YamlNode& node) { return parseEnum(node, getSideNames(), "side"); }

PathPoint mirrorPoint(const PathPoint& p, const Body& body) {
    PathPoint m = p;
    m.p_S_m[1] = -p.p_S_m[1];
    if (const Segment* s = body.findSegment(p.segment); s && !s->mirror.empty())
        m.segment = s->mirror;
    return m;
}

MuscleSpec makeSided(const FileMuscle& m, Side published, Side wanted, const Body& body) {
    MuscleSpec spec = m.spec;
    spec.side = getSideSuffix(wanted);
    spec.id = spec.muscle + (spec.section.empty() ? "" : "_" + spec.section) + "_" + spec.side;
    if (wanted != published)
        for (PathPoint& p : spec.path) p = mirrorPoint(p, body);
    return spec;
}

// The selection's field that names `id` (an include element, or its corrections entry), for
// error messages; the entry itself if there is none.
YamlNode findSelectionField(const YamlNode& selection, const std::string& field,
                            const std::string& id) {
    const std::optional<YamlNode> list = selection.find(field);
    if (!list) return selection;
    if (list->isMap()) return list->find(id).value_or(*list);
    for (const YamlNode& e : list->elements())
        if (e.isScalar() && e.asString() == id) return e;
    return *list;
}

void applyCorrection(const FileMuscle& m, const std::string& name, const YamlNode& where,
                     MuscleSpec& spec, const Body& body, bool mirrored) {
    std::vector<std::string> names;
    for (const Correction& c : m.corrections) {
        names.push_back(c.name);
        if (c.name != name) continue;
        const auto side = [&](const PathPoint& p) { return mirrored ? mirrorPoint(p, body) : p; };
        for (const auto& [place, p] : c.ends)
            (place == MusclePathField::Place::Origin ? spec.path.front() : spec.path.back()) =
                side(p);
        if (c.fscale_N) spec.*getMuscleForceField().member = *c.fscale_N;
        spec.note +=
            (spec.note.empty() ? "" : " ") + std::string("[correction '") + name + "' applied]";
        return;
    }
    where.fail("muscle " + spec.id + " has no correction '" + name + "'" + didYouMean(name, names));
}

std::vector<MuscleGroup> parseGroups(const YamlNode& root) {
    std::vector<MuscleGroup> groups;
    const std::optional<YamlNode> node = root.find(getMuscleFileKeys().groups);
    if (!node) return groups;
    for (const YamlNode& g : node->elements()) {
        g.checkKeys(getFieldKeys(getMuscleGroupLabelFields()));
        MuscleGroup group;
        parseLabels(g, getMuscleGroupLabelFields(), group);
        groups.push_back(group);
    }
    return groups;
}

MuscleSpec parseDefaults(const YamlNode& root, const UnitSystem& u) {
    const MuscleFileKeys& keys = getMuscleFileKeys();
    MuscleSpec defaults;
    defaults.region = root.at(keys.region).asString();
    if (auto d = root.find(keys.defaults)) {
        d->checkKeys(getMuscleParameterKeys());
        parseMuscleParameters(*d, defaults, &u);
    }
    return defaults;
}

}  // namespace

std::string getSideSuffix(Side side) { return side == Side::Right ? "r" : "l"; }

const std::vector<std::string>& getMuscleParameterKeys() {
    static const std::vector<std::string> keys = [] {
        const MuscleModelKeys& model = getMuscleModelKeys();
        std::vector<std::string> k{model.variant, model.start_recruited};
        for (const MuscleNumberField& f : getMuscleNumberFields()) k.push_back(f.key);
        return k;
    }();
    return keys;
}

namespace {

// The factor to SI of a bare number of kind d in a muscle file of units `u`.
double getFileFactor(const UnitSystem& u, Dimension d) {
    if (d == Dimension::Time) return u.time_s;
    if (d == Dimension::Length) return u.length_m;
    if (d == Dimension::Rate) return 1.0 / u.time_s;
    return 1.0;
}

double parseNumberField(const YamlNode& node, const MuscleNumberField& f, const UnitSystem* u) {
    if (f.dimension == Dimension::Dimensionless) return node.asDoubleIn(f.lo, f.hi);
    const std::optional<double> factor =
        u ? std::optional<double>(getFileFactor(*u, f.dimension)) : std::nullopt;
    const double x = parseInFileUnit(node, factor, f.dimension);
    if (!(f.lo_inclusive ? x >= f.lo : x > f.lo)) node.fail(f.bound_message);
    return x;
}

}  // namespace

void parseMuscleParameters(const YamlNode& node, MuscleSpec& spec, const UnitSystem* u) {
    const MuscleModelKeys& keys = getMuscleModelKeys();
    if (auto v = node.find(keys.variant))
        spec.variant = parseEnum(*v, getMuscleVariantNames(), "muscle model variant");
    if (auto s = node.find(keys.start_recruited)) spec.start_recruited = s->asBool();
    for (const MuscleNumberField& f : getMuscleNumberFields())
        if (auto n = node.find(f.key)) f.set(spec, parseNumberField(*n, f, u));
}

Musculature loadMuscleFile(const YamlNode& root, const Body& body,
                           const MuscleFileSelection& selection, const YamlNode& selectionNode) {
    const MuscleFileKeys& keys = getMuscleFileKeys();
    const MusculatureEntryKeys& entryKeys = getMusculatureEntryKeys();
    std::vector<std::string> allowed = keys.getAll();
    allowed.push_back(getMuscleListKey());
    root.checkKeys(allowed);
    const UnitSystem u = UnitSystem::parse(root.at(keys.units),
                                           {Dimension::Length, Dimension::Force, Dimension::Time});
    const Side published = parseSide(root.at(keys.side));
    const MuscleSpec defaults = parseDefaults(root, u);
    std::vector<FileMuscle> fileMuscles;
    for (const YamlNode& m : root.at(getMuscleListKey()).elements())
        fileMuscles.push_back(parseFileMuscle(m, body, u, defaults));

    Musculature out;
    out.groups = parseGroups(root);
    std::set<std::string> known;
    std::vector<std::string> allIds;
    for (Side side : selection.sides) {
        for (const FileMuscle& m : fileMuscles) {
            MuscleSpec spec = makeSided(m, published, side, body);
            if (!known.insert(spec.id).second) m.node.fail("duplicate muscle id '" + spec.id + "'");
            allIds.push_back(spec.id);
            const bool wanted = !selection.include ||
                                std::find(selection.include->begin(), selection.include->end(),
                                          spec.id) != selection.include->end();
            if (!wanted) continue;
            if (auto c = selection.corrections.find(spec.id); c != selection.corrections.end())
                for (const std::string& name : c->second)
                    applyCorrection(
                        m, name, findSelectionField(selectionNode, entryKeys.corrections, spec.id),
                        spec, body, side != published);
            out.muscles.push_back(spec);
        }
    }
    const auto checkId = [&](const std::string& id, const std::string& field) {
        if (known.count(id)) return;
        findSelectionField(selectionNode, field, id)
            .fail("unknown muscle id '" + id + "' in " + root.file() + didYouMean(id, allIds));
    };
    if (selection.include)
        for (const std::string& id : *selection.include) checkId(id, entryKeys.include);
    for (const auto& [id, names] : selection.corrections) checkId(id, entryKeys.corrections);
    return out;
}

void applyMuscleParameters(const YamlNode& node, Musculature& musculature) {
    const MuscleParameterPartKeys& parts = getMuscleParameterParts();
    node.checkKeys(parts.getAll());
    const std::vector<std::string>& keys = getMuscleParameterKeys();
    if (auto all = node.find(parts.all)) {
        all->checkKeys(keys);
        for (MuscleSpec& m : musculature.muscles) parseMuscleParameters(*all, m, nullptr);
    }
    if (auto groups = node.find(parts.groups)) {
        for (const auto& [name, params] : groups->entries()) {
            params.checkKeys(keys);
            bool any = false;
            for (MuscleSpec& m : musculature.muscles)
                if (m.group == name) {
                    parseMuscleParameters(params, m, nullptr);
                    any = true;
                }
            if (!any) params.fail("no selected muscle belongs to group '" + name + "'");
        }
    }
    if (auto muscles = node.find(parts.muscles)) {
        std::vector<std::string> ids;
        for (const MuscleSpec& m : musculature.muscles) ids.push_back(m.id);
        for (const auto& [id, params] : muscles->entries()) {
            params.checkKeys(keys);
            auto it = std::find_if(musculature.muscles.begin(), musculature.muscles.end(),
                                   [&id = id](const MuscleSpec& m) { return m.id == id; });
            if (it == musculature.muscles.end())
                params.fail("unknown muscle id '" + id + "'" + didYouMean(id, ids));
            parseMuscleParameters(params, *it, nullptr);
        }
    }
}

void foldFscaleFactors(Musculature& musculature) {
    for (MuscleSpec& m : musculature.muscles) {
        m.fscale_N *= m.fscale_factor;
        m.fscale_factor = 1;
    }
}

}  // namespace atb::io
