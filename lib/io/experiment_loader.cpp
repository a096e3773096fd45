#include "io/experiment_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/added_mass_schema.h"
#include "io/body_loader.h"
#include "io/did_you_mean.h"
#include "io/enum_parse.h"
#include "io/environment_loader.h"
#include "io/experiment_schema.h"
#include "io/folder_name.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/input_kind.h"
#include "io/loading_schema.h"
#include "io/metric_schema.h"
#include "io/musculature_loader.h"
#include "io/output_schema.h"
#include "io/physical_limits.h"
#include "io/posture_schema.h"
#include "io/quantity.h"
#include "io/reference_loader.h"
#include "io/selection_schema.h"
#include "io/simulation_schema.h"
#include "sim/run_budget.h"

namespace atb::io {

namespace {

std::vector<std::string> getSegmentNames(const Body& body) {
    std::vector<std::string> names;
    for (const Segment& s : body.segments) names.push_back(s.name);
    return names;
}

std::string parseSegmentName(const YamlNode& node, const Body& body) {
    const std::string name = node.asString();
    if (!body.findSegment(name))
        node.fail("unknown segment" + didYouMean(name, getSegmentNames(body)));
    return name;
}

bool contains(const std::vector<std::string>& items, const std::string& item) {
    return std::find(items.begin(), items.end(), item) != items.end();
}

std::string parseSimulatedSegment(const YamlNode& node, const Body& body,
                                  const BodySelection& sel) {
    const std::string name = parseSegmentName(node, body);
    if (!contains(sel.segments, name)) node.fail("segment is not simulated (see body.segments)");
    return name;
}

// A joint between two simulated segments; `what` names its use in the error.
const Joint& parseSimulatedJoint(const YamlNode& node, const Body& body, const BodySelection& sel,
                                 const std::string& what) {
    const std::string name = node.asString();
    const Joint* joint = body.findJoint(name);
    if (!joint) {
        std::vector<std::string> names;
        for (const Joint& j : body.joints) names.push_back(j.name);
        node.fail("unknown joint" + didYouMean(name, names));
    }
    if (!contains(sel.segments, joint->proximal) || !contains(sel.segments, joint->distal))
        node.fail(what + " must connect two simulated segments");
    return *joint;
}

// A reference segment of an output (any segment of the body: one not simulated stays at its
// posture pose), or the vehicle.
std::string parseReference(const YamlNode& node, const Body& body) {
    return node.asString() == kVehicleReference ? kVehicleReference : parseSegmentName(node, body);
}

// Two segments [A, B] of the body.
void parseSegmentPair(const YamlNode& node, const Body& body, std::string& a, std::string& b) {
    const std::vector<YamlNode> segments = node.elements();
    if (segments.size() != 2) node.fail("expected two segments [A, B]");
    a = parseSegmentName(segments[0], body);
    b = parseSegmentName(segments[1], body);
}

std::vector<std::string> parseColumns(const YamlNode& node) {
    std::vector<std::string> columns = node.asStringList();
    if (columns.empty()) node.fail("expected at least one column");
    return columns;
}

template <class T>
void parseOutputField(const YamlNode& node, const OutputField<T>& f, const Experiment& e, T& out) {
    using Kind = typename OutputField<T>::Kind;
    const auto text = [&]() -> std::string& { return out.*std::get<std::string T::*>(f.member); };
    switch (f.kind) {
        case Kind::Name:
            text() = node.asString();
            break;
        case Kind::SimulatedSegment:
            text() = parseSimulatedSegment(node, e.body, e.selection);
            break;
        case Kind::SimulatedJoint:
            text() = parseSimulatedJoint(node, e.body, e.selection, "an output joint").name;
            break;
        case Kind::Reference:
            text() = parseReference(node, e.body);
            break;
        case Kind::Point:
            out.*std::get<Vector3 T::*>(f.member) = parseVector3Quantity(node, Dimension::Length);
            break;
        case Kind::Flag:
            out.*std::get<bool T::*>(f.member) = node.asBool();
            break;
        case Kind::SegmentPair: {
            const auto& pair = std::get<std::array<std::string T::*, 2>>(f.member);
            parseSegmentPair(node, e.body, out.*pair[0], out.*pair[1]);
            break;
        }
        case Kind::Axis:
            out.*std::get<int T::*>(f.member) = parseEnum(node, getAxisNames(), "axis");
            break;
        case Kind::Columns:
            out.*std::get<std::vector<std::string> T::*>(f.member) = parseColumns(node);
            break;
    }
}

// An output from its field list: the required fields first in the list's order.
template <class T>
T parseOutput(const YamlNode& node, const std::vector<OutputField<T>>& fields,
              const Experiment& e) {
    node.checkKeys(getFieldKeys(fields));
    T out;
    for (const OutputField<T>& f : fields)
        if (auto n = findFieldNode(node, f.key, f.required)) parseOutputField(*n, f, e, out);
    return out;
}

AccelerometerOutput parseAccelerometer(const YamlNode& node, const Experiment& e) {
    AccelerometerOutput a = parseOutput(node, getAccelerometerFields(), e);
    if (!node.has(getMemberKey(getAccelerometerFields(), &AccelerometerOutput::axes)))
        a.axes = a.segment;
    return a;
}

// outputs.segments: a list of simulated segments, or `all` of them.
std::vector<std::string> parseSegmentOutputs(const YamlNode& node, const Experiment& e) {
    if (node.isScalar() && node.asString() == "all") return e.selection.segments;
    if (!node.isSequence()) node.fail("expected a list of simulated segments, or all");
    std::vector<std::string> out;
    for (const YamlNode& seg : node.elements())
        out.push_back(parseSimulatedSegment(seg, e.body, e.selection));
    return out;
}

// Each (segment, reference) once: a second would repeat its columns.
std::vector<AngularOutput> parseAngularOutputs(const YamlNode& node, const Experiment& e) {
    std::vector<AngularOutput> out;
    for (const YamlNode& n : node.elements()) {
        const AngularOutput a = parseOutput(n, getAngularOutputFields(), e);
        if (std::find(out.begin(), out.end(), a) != out.end())
            n.fail("segment " + a.segment + " relative to " + a.relative_to + " is listed twice");
        out.push_back(a);
    }
    return out;
}

// outputs.muscle_moments: joints between simulated segments, each once.
std::vector<std::string> parseMuscleMomentJoints(const YamlNode& node, const Experiment& e) {
    std::vector<std::string> out;
    for (const YamlNode& j : node.elements()) {
        const std::string name =
            parseSimulatedJoint(j, e.body, e.selection, "a muscle_moments joint").name;
        if (contains(out, name)) j.fail("joint listed twice");
        out.push_back(name);
    }
    return out;
}

std::vector<JointLoadOutput> parseJointLoadOutputs(const YamlNode& node, const Experiment& e) {
    std::vector<JointLoadOutput> out;
    for (const YamlNode& n : node.elements()) {
        const JointLoadOutput j = parseOutput(n, getJointLoadOutputFields(), e);
        if (std::find(out.begin(), out.end(), j) != out.end())
            n.fail("joint " + j.joint + " in " + j.axes + " axes is listed twice");
        out.push_back(j);
    }
    return out;
}

// Contacts and fixed segments act on simulated segments only.
void checkEnvironmentSegments(const YamlNode& node, const Experiment& e) {
    const EnvironmentKeys& keys = getEnvironmentKeys();
    for (const PlaneContact& c : e.environment.contacts)
        if (!contains(e.selection.segments, c.segment))
            node.at(keys.contacts).fail("contact segment " + c.segment + " is not simulated");
    for (const std::string& s : e.environment.fixed_segments) {
        if (!contains(e.selection.segments, s))
            node.at(keys.fixed_segments).fail("segment " + s + " is not simulated");
        if (s == e.selection.base && e.selection.base_joint == BaseJoint::Weld)
            node.at(keys.fixed_segments)
                .fail("the base " + s + " is already welded to the vehicle");
    }
}

void checkSeatingPlanes(const YamlNode& node, const Experiment& e) {
    std::vector<std::string> names;
    for (const Plane& p : e.environment.planes) names.push_back(p.name);
    const std::vector<YamlNode> planes =
        node.at(getMemberKey(getSeatingFields(), &Seating::planes)).elements();
    for (std::size_t i = 0; i < planes.size(); ++i)
        if (!contains(names, e.posture.seating->planes[i]))
            planes[i].fail("unknown plane" + didYouMean(e.posture.seating->planes[i], names));
}

// The file a `file:` field names, relative to the experiment; a file that cannot be read (see
// readInputFile) is an error at that field.
YamlNode loadReferencedFile(const YamlNode& field) {
    const std::string path = field.resolveRelativePath(field.asString());
    std::string text;
    try {
        text = readInputFile(path);
    } catch (const InputError& e) {
        field.fail(e.what());
    }
    return YamlNode::parse(text, path);
}

Body parseBodySource(const YamlNode& node) {
    const SourceKeys& keys = getSourceKeys();
    if (auto inlineBody = node.find(keys.inline_data)) return loadBody(*inlineBody);
    return loadBody(loadReferencedFile(node.at(keys.file)));
}

// Distinct segments of the body.
std::vector<std::string> parseSelectedSegments(const YamlNode& node, const Body& body) {
    std::vector<std::string> segments;
    for (const YamlNode& s : node.elements()) {
        const std::string name = parseSegmentName(s, body);
        if (contains(segments, name)) s.fail("segment listed twice");
        segments.push_back(name);
    }
    return segments;
}

void parseSelectionField(const YamlNode& node, const SelectionField& f, const Body& body,
                         BodySelection& sel) {
    using K = SelectionField::Kind;
    using S = BodySelection;
    switch (f.kind) {
        case K::Segments:
            sel.*std::get<std::vector<std::string> S::*>(f.member) =
                parseSelectedSegments(node, body);
            break;
        case K::Base: {
            const std::string base = parseSegmentName(node, body);
            if (!contains(sel.segments, base))
                node.fail("the base segment must be one of body.segments");
            sel.*std::get<std::string S::*>(f.member) = base;
            break;
        }
        case K::BaseJoint:
            sel.*std::get<BaseJoint S::*>(f.member) =
                parseEnum(node, getBaseJointNames(), "base joint");
            break;
        case K::LockedJoints:
            for (const YamlNode& j : node.elements())
                (sel.*std::get<std::vector<std::string> S::*>(f.member))
                    .push_back(parseSimulatedJoint(j, body, sel, "a locked joint").name);
            break;
    }
}

// The segments are read first: the base and the locked joints must be simulated.
BodySelection parseSelection(const YamlNode& node, const Body& body) {
    BodySelection sel;
    sel.segments = getSegmentNames(body);
    for (const SelectionField& f : getSelectionFields())
        if (auto n = findFieldNode(node, f.key, f.required)) parseSelectionField(*n, f, body, sel);
    return sel;
}

std::vector<std::string> getBodyKeys() {
    const SourceKeys& source = getSourceKeys();
    std::vector<std::string> keys{source.file, source.inline_data};
    for (const std::string& k : getFieldKeys(getSelectionFields())) keys.push_back(k);
    return keys;
}

// The simulated segments must form one tree through the base.
void checkSimulatedTree(const YamlNode& node, const Body& body, const BodySelection& sel) {
    const std::vector<std::string> loose = body.findDisconnected(sel.segments, sel.base);
    if (!loose.empty())
        node.find(getMemberKey(getSelectionFields(), &BodySelection::segments))
            .value_or(node)
            .fail("segment " + loose.front() + " is not connected to the base " + sel.base +
                  " through simulated segments");
}

Seating parseSeating(const YamlNode& node) {
    node.checkKeys(getFieldKeys(getSeatingFields()));
    Seating s;
    for (const SeatingField& f : getSeatingFields()) {
        const std::optional<YamlNode> n = findFieldNode(node, f.key, f.required);
        if (!n) continue;
        if (f.kind == SeatingField::Kind::Length) {
            s.*std::get<double Seating::*>(f.member) = parseQuantity(*n, Dimension::Length);
            continue;
        }
        std::vector<std::string>& planes =
            s.*std::get<std::vector<std::string> Seating::*>(f.member);
        planes = n->asStringList();
        if (planes.empty() || planes.size() > 2) n->fail("name one or two planes");
    }
    return s;
}

SegmentOrientation parseOrientation(const YamlNode& node) {
    node.checkKeys(getFieldKeys(getOrientationFields()));
    SegmentOrientation o;
    for (const OrientationField& f : getOrientationFields()) {
        const std::optional<YamlNode> n = node.find(f.key);
        if (!n) continue;
        if (f.component == OrientationField::kWhole)
            o.*f.member = parseVector3Quantity(*n, f.dimension);
        else
            (o.*f.member)[f.component] = parseQuantity(*n, f.dimension);
    }
    return o;
}

// A segment listed replaces that segment's entry, the other segments keep theirs.
void readOrientations(const YamlNode& node, const Body& body,
                      std::map<std::string, SegmentOrientation>& segments) {
    for (const auto& [name, angles] : node.entries()) {
        if (!body.findSegment(name))
            angles.fail("unknown segment '" + name + "'" + didYouMean(name, getSegmentNames(body)));
        segments[name] = parseOrientation(angles);
    }
}

void readPostureField(const YamlNode& node, const PostureField& f, const Body& body, Posture& p) {
    using K = PostureField::Kind;
    switch (f.kind) {
        case K::Vector:
            p.*std::get<Vector3 Posture::*>(f.member) = parseVector3Quantity(node, f.dimension);
            break;
        case K::Segment:
            p.*std::get<std::string Posture::*>(f.member) = parseSegmentName(node, body);
            break;
        case K::Orientations:
            readOrientations(
                node, body,
                p.*std::get<std::map<std::string, SegmentOrientation> Posture::*>(f.member));
            break;
        case K::Seating:
            p.*std::get<std::optional<Seating> Posture::*>(f.member) = parseSeating(node);
            break;
    }
}

// Reads the posture keys present in `node` over `p`.
void readPostureKeys(const YamlNode& node, const Body& body, Posture& p) {
    for (const PostureField& f : getPostureFields())
        if (auto n = node.find(f.key)) readPostureField(*n, f, body, p);
}

// The experiment's posture, optionally from a posture file (`file:`, relative to the
// experiment) whose keys the experiment's own keys then replace.
Posture parsePosture(const YamlNode& node, const Body& body) {
    const std::string& fileKey = getSourceKeys().file;
    std::vector<std::string> keys = getFieldKeys(getPostureFields());
    keys.push_back(fileKey);
    node.checkKeys(keys);
    Posture p;
    if (auto f = node.find(fileKey)) {
        const YamlNode file = loadReferencedFile(*f);
        std::vector<std::string> fileKeys = getFieldKeys(getPostureFields());
        fileKeys.push_back(getUnitsKey());  // a posture file declares its own units
        file.checkKeys(fileKeys);
        if (auto units = file.find(getUnitsKey())) DeclaredUnits::parse(*units);
        readPostureKeys(file, body, p);
    }
    readPostureKeys(node, body, p);
    return p;
}

MuscleFileSelection parseMuscleSelection(const YamlNode& node) {
    const MusculatureEntryKeys& keys = getMusculatureEntryKeys();
    MuscleFileSelection sel;
    if (auto side = node.find(keys.side)) {
        if (side->asString() == keys.both) {
            sel.sides = {Side::Right, Side::Left};
        } else {
            EnumNames<Side> names = getSideNames();
            names.emplace_back(Side::Right, keys.both);  // listed as known, handled above
            sel.sides = {parseEnum(*side, names, "side")};
        }
    }
    if (auto include = node.find(keys.include)) sel.include = include->asStringList();
    if (auto corrections = node.find(keys.corrections))
        for (const auto& [id, names] : corrections->entries())
            sel.corrections[id] = names.isSequence() ? names.asStringList()
                                                     : std::vector<std::string>{names.asString()};
    return sel;
}

void appendMusculature(Musculature& into, Musculature more, const YamlNode& where) {
    for (MuscleSpec& m : more.muscles) {
        for (const MuscleSpec& existing : into.muscles)
            if (existing.id == m.id) where.fail("duplicate muscle id '" + m.id + "'");
        into.muscles.push_back(std::move(m));
    }
    for (MuscleGroup& g : more.groups) {
        const bool known = std::any_of(into.groups.begin(), into.groups.end(),
                                       [&](const MuscleGroup& e) { return e.name == g.name; });
        if (!known) into.groups.push_back(std::move(g));
    }
}

Musculature parseMusculature(const YamlNode& list, const Body& body) {
    const SourceKeys& source = getSourceKeys();
    Musculature out;
    for (const YamlNode& entry : list.elements()) {
        entry.checkKeys(getMusculatureEntryKeys().getAll());
        const MuscleFileSelection selection = parseMuscleSelection(entry);
        const std::optional<YamlNode> data = entry.find(source.inline_data);
        const YamlNode file = data ? *data : loadReferencedFile(entry.at(source.file));
        appendMusculature(out, loadMuscleFile(file, body, selection, entry), entry);
    }
    return out;
}

std::vector<std::string> parseVoluntaryGroups(const YamlNode& node, const Musculature& m) {
    std::vector<std::string> names;
    for (const MuscleGroup& g : m.groups) names.push_back(g.name);
    std::vector<std::string> out;
    for (const YamlNode& g : node.elements()) {
        const std::string name = g.asString();
        if (!contains(names, name)) g.fail("unknown muscle group" + didYouMean(name, names));
        out.push_back(name);
    }
    return out;
}

void parseAddedMassField(const YamlNode& node, const AddedMassField& f, const Body& body,
                         AddedMass& a) {
    using K = AddedMassField::Kind;
    switch (f.kind) {
        case K::Name:
            a.*std::get<std::string AddedMass::*>(f.member) = node.asString();
            break;
        case K::Segment:
            a.*std::get<std::string AddedMass::*>(f.member) = parseSegmentName(node, body);
            break;
        case K::Point: {
            const Vector3 p_S_m = parseVector3Quantity(node, Dimension::Length);
            failOnProblem(node, findBodyLengthProblem(p_S_m));
            a.*std::get<Vector3 AddedMass::*>(f.member) = p_S_m;
            break;
        }
        case K::Mass: {
            const double mass_kg = parseQuantity(node, Dimension::Mass);
            if (!(mass_kg > 0)) node.fail("must be > 0");
            failOnProblem(node, findMassProblem(mass_kg, 0));
            a.*std::get<double AddedMass::*>(f.member) = mass_kg;
            break;
        }
    }
}

AddedMass parseAddedMass(const YamlNode& node, const Body& body) {
    node.checkKeys(getFieldKeys(getAddedMassFields()));
    AddedMass a;
    for (const AddedMassField& f : getAddedMassFields())
        parseAddedMassField(node.at(f.key), f, body, a);
    return a;
}

void parseLoadingField(const YamlNode& node, const LoadingField& f, const Body& body, Loading& l) {
    if (f.kind == LoadingField::Kind::Gravity) {
        Vector3& g_G = l.*std::get<Vector3 Loading::*>(f.member);
        g_G = parseVector3Quantity(node, Dimension::Acceleration);
        failOnProblem(node, findGravityProblem(g_G));
        return;
    }
    for (const YamlNode& m : node.elements())
        (l.*std::get<std::vector<AddedMass> Loading::*>(f.member))
            .push_back(parseAddedMass(m, body));
}

Loading parseLoading(const YamlNode& node, const Body& body) {
    node.checkKeys(getFieldKeys(getLoadingFields()));
    Loading l;
    for (const LoadingField& f : getLoadingFields())
        if (auto n = node.find(f.key)) parseLoadingField(*n, f, body, l);
    return l;
}

double parsePositiveTime(const YamlNode& node) {
    const double t = parseQuantity(node, Dimension::Time);
    if (!(t > 0)) node.fail("must be > 0 s");
    return t;
}

std::string formatCount(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", x);
    return text;
}

// A count such as max_steps: a whole number within [lo, hi].
long parseCount(const YamlNode& node, double lo, double hi) {
    const double x = node.asDoubleIn(lo, hi);
    if (x != std::floor(x)) node.fail("must be a whole number");
    return static_cast<long>(x);
}

double parseSimulationField(const YamlNode& node, const SimulationField& f) {
    switch (f.kind) {
        case SimulationField::Kind::PositiveTime:
            return parsePositiveTime(node);
        case SimulationField::Kind::NonNegativeTime: {
            const double t = parseQuantity(node, Dimension::Time);
            if (!(t >= 0)) node.fail("must be >= 0 s");
            return t;
        }
        case SimulationField::Kind::Number:
            return node.asDoubleIn(f.lo, f.hi);
        case SimulationField::Kind::Count:
            return static_cast<double>(parseCount(node, f.lo, f.hi));
    }
    return 0;
}

// The rows the settings imply are checked here, where the error can name the line.
void checkOutputRows(const YamlNode& node, const SimulationSettings& s) {
    const SimulationKeys& keys = getSimulationKeys();
    const double rows = sim::calcOutputRows(s);
    if (rows > s.limits.max_output_rows)
        node.at(node.has(keys.output_interval) ? keys.output_interval : keys.duration)
            .fail("the run would write " + formatCount(rows) + " output rows (" + keys.duration +
                  " / " + keys.output_interval + " + 1), more than " +
                  getSimulationPath(keys.max_output_rows) + " = " +
                  std::to_string(s.limits.max_output_rows));
}

SimulationSettings parseSimulation(const YamlNode& node) {
    const SimulationKeys& keys = getSimulationKeys();
    std::vector<std::string> allowed = getFieldKeys(getSimulationFields());
    allowed.insert(allowed.begin() + 2, keys.integrator);
    node.checkKeys(allowed);
    node.at(keys.duration);  // required: the only field without a default
    SimulationSettings s;
    for (const SimulationField& f : getSimulationFields())
        if (auto n = node.find(f.key)) f.set(s, parseSimulationField(*n, f));
    if (s.output_interval_s > s.duration_s)
        node.at(keys.output_interval).fail("must not exceed the duration");
    if (auto i = node.find(keys.integrator))
        s.integrator = parseEnum(*i, getIntegratorNames(), "integrator");
    for (const std::string& key : {keys.fixed_step, keys.step_floor})
        if (isImplicitDamping(s.integrator) && node.has(key))
            node.at(key).fail("needs one of Simbody's integrators, not " +
                              getEnumName(getIntegratorNames(), s.integrator));
    checkOutputRows(node, s);
    return s;
}

// "'a', 'b' or 'c'" (quoted) or "a or b".
std::string formatAlternatives(const std::vector<std::string>& words, bool quoted) {
    std::string text;
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (i > 0) text += i + 1 == words.size() ? " or " : ", ";
        text += quoted ? "'" + words[i] + "'" : words[i];
    }
    return text;
}

// The condition's quantity and its threshold under the name of its crossing direction.
void parseCondition(const YamlNode& node, const ConditionFields& f, MetricSpec& m) {
    std::vector<std::string> keys{f.quantity_key};
    const std::vector<std::string> crossings = getNames(getCrossingDirectionNames());
    keys.insert(keys.end(), crossings.begin(), crossings.end());
    node.checkKeys(keys);
    m.*f.quantity = node.at(f.quantity_key).asString();
    const auto given = std::count_if(crossings.begin(), crossings.end(),
                                     [&node](const std::string& c) { return node.has(c); });
    if (given != 1) node.fail("give exactly one of " + formatAlternatives(crossings, false));
    for (const auto& [direction, key] : getCrossingDirectionNames())
        if (auto threshold = node.find(key)) {
            m.*f.direction = direction;
            m.*f.threshold = threshold->asDouble();
        }
}

void parseMetricField(const YamlNode& node, const MetricField& f, MetricSpec& m) {
    using K = MetricField::Kind;
    using M = MetricSpec;
    switch (f.kind) {
        case K::Quantity:
            m.source_location = node.location();
            [[fallthrough]];
        case K::Name:
        case K::Text:
            m.*std::get<std::string M::*>(f.member) = node.asString();
            break;
        case K::AtTime:
            m.kind = MetricKind::AtTime;
            m.*std::get<double M::*>(f.member) = parseQuantity(node, Dimension::Time);
            break;
        case K::Peak:
            m.*std::get<MetricKind M::*>(f.member) = parseEnum(node, getMetricPeakNames(), "peak");
            break;
        case K::Condition:
            m.kind = MetricKind::AtCondition;
            parseCondition(node, std::get<const ConditionFields& (*)()>(f.member)(), m);
            break;
        case K::Flag:
            m.*std::get<bool M::*>(f.member) = node.asBool();
            break;
        case K::Number:
            m.*std::get<double M::*>(f.member) = node.asDouble();
            break;
        case K::OptionalNumber:
            m.*std::get<std::optional<double> M::*>(f.member) = node.asDouble();
            break;
    }
}

MetricSpec parseMetric(const YamlNode& node) {
    node.checkKeys(getFieldKeys(getMetricFields()));
    std::vector<std::string> measures;
    int given = 0;
    for (const MetricField& f : getMetricFields())
        if (isMetricMeasure(f)) {
            measures.push_back(f.key);
            given += node.has(f.key);
        }
    if (given != 1)
        node.fail("a metric needs exactly one of " + formatAlternatives(measures, true));
    MetricSpec m;
    for (const MetricField& f : getMetricFields())
        if (auto n = findFieldNode(node, f.key, f.required)) parseMetricField(*n, f, m);
    return m;
}

}  // namespace

Experiment loadExperiment(const YamlNode& root) {
    checkInputKind(root, {InputKind::Experiment}, "an experiment");
    const ExperimentKeys& keys = getExperimentKeys();
    if (auto units = root.find(keys.units)) DeclaredUnits::parse(*units);
    root.checkKeys(keys.getAll());
    Experiment e;
    e.name = root.at(keys.name).asString();
    if (const std::optional<std::string> problem = findFolderNameProblem(e.name))
        root.at(keys.name).fail(*problem);
    if (auto d = root.find(keys.description)) e.description = d->asString();
    e.source_file = root.file();
    const YamlNode bodyNode = root.at(keys.body);
    bodyNode.checkKeys(getBodyKeys());
    e.body = parseBodySource(bodyNode);
    e.selection = parseSelection(bodyNode, e.body);
    checkSimulatedTree(bodyNode, e.body, e.selection);
    if (auto p = root.find(keys.posture)) e.posture = parsePosture(*p, e.body);
    if (e.posture.v_G_base_m_per_s != Vector3{} && e.selection.base_joint == BaseJoint::Weld)
        root.at(keys.posture)
            .at(getPostureKey(&Posture::v_G_base_m_per_s))
            .fail("the base " + e.selection.base +
                  " is welded to the vehicle: base_velocity "
                  "needs body.base_joint: free");
    if (auto m = root.find(keys.musculature)) e.musculature = parseMusculature(*m, e.body);
    if (auto params = root.find(keys.muscle_parameters))
        applyMuscleParameters(*params, e.musculature);
    foldFscaleFactors(e.musculature);
    if (auto v = root.find(keys.voluntary_groups))
        e.voluntary_groups = parseVoluntaryGroups(*v, e.musculature);
    if (auto l = root.find(keys.loading)) e.loading = parseLoading(*l, e.body);
    if (auto env = root.find(keys.environment)) {
        e.environment = loadEnvironment(*env, e.body);
        checkEnvironmentSegments(*env, e);
    }
    if (e.posture.seating)
        checkSeatingPlanes(root.at(keys.posture).at(getPostureKey(&Posture::seating)), e);
    e.simulation = parseSimulation(root.at(keys.simulation));
    if (auto o = root.find(keys.outputs)) {
        const OutputKeys& outputs = getOutputKeys();
        o->checkKeys(outputs.getAll());
        if (auto points = o->find(outputs.points))
            for (const YamlNode& p : points->elements())
                e.point_outputs.push_back(parseOutput(p, getPointOutputFields(), e));
        if (auto accelerometers = o->find(outputs.accelerometers))
            for (const YamlNode& a : accelerometers->elements())
                e.accelerometers.push_back(parseAccelerometer(a, e));
        if (auto segs = o->find(outputs.segments))
            e.segment_outputs = parseSegmentOutputs(*segs, e);
        if (auto angles = o->find(outputs.segment_angles))
            for (const YamlNode& a : angles->elements())
                e.segment_angles.push_back(parseOutput(a, getSegmentAngleFields(), e));
        if (auto a = o->find(outputs.angular)) e.angular_outputs = parseAngularOutputs(*a, e);
        if (auto loads = o->find(outputs.joint_loads))
            e.joint_loads = parseJointLoadOutputs(*loads, e);
        if (auto m = o->find(outputs.muscle_moments))
            e.muscle_moment_joints = parseMuscleMomentJoints(*m, e);
        if (auto sums = o->find(outputs.sums))
            for (const YamlNode& s : sums->elements())
                e.sums.push_back(parseOutput(s, getSumFields(), e));
    }
    if (auto metrics = root.find(keys.metrics))
        for (const YamlNode& m : metrics->elements()) e.metrics.push_back(parseMetric(m));
    return e;
}

namespace {

Experiment loadControl(const YamlNode& root, const YamlNode& control) {
    const ControlKeys& keys = getControlKeys();
    const ExperimentKeys& experiment = getExperimentKeys();
    control.checkKeys(keys.getAll());
    YamlNode copy = root.clone();
    copy.applyOverride(experiment.name + "=" + control.at(keys.name).asString());
    if (auto d = control.find(keys.description))
        copy.applyOverride(experiment.description + "=" + d->text());
    if (auto set = control.find(keys.set))
        for (const auto& [path, value] : set->entries())
            copy.applyOverride(path + "=" + value.text());
    return loadExperiment(copy);
}

ComparisonSpec parseComparison(const YamlNode& node, const Experiment& main) {
    const ComparisonKeys& keys = getComparisonKeys();
    node.checkKeys(keys.getAll());
    ComparisonSpec c;
    c.name = node.at(keys.name).asString();
    if (node.has(keys.difference) == node.has(keys.lag))
        node.fail("give exactly one of " + keys.difference + " or " + keys.lag);
    if (auto d = node.find(keys.difference)) {
        c.kind = ComparisonSpec::Kind::Difference;
        c.metric = d->asString();
        std::vector<std::string> names;
        for (const MetricSpec& m : main.metrics) names.push_back(m.name);
        if (!contains(names, c.metric)) d->fail("unknown metric" + didYouMean(c.metric, names));
    } else {
        const YamlNode lag = node.at(keys.lag);
        lag.checkKeys(keys.getLagKeys());
        c.kind = ComparisonSpec::Kind::Lag;
        c.quantity = lag.at(keys.quantity).asString();
        c.until_s = parseQuantity(lag.at(keys.until), Dimension::Time);
        if (auto m = lag.find(keys.max_shift)) c.max_shift_s = parseQuantity(*m, Dimension::Time);
        if (!(c.max_shift_s > 0) || !(c.until_s > c.max_shift_s))
            lag.fail("need 0 < " + keys.max_shift + " < " + keys.until);
    }
    if (auto r = node.find(keys.reference)) c.reference = r->asDouble();
    if (auto n = node.find(keys.reference_note)) c.reference_note = n->asString();
    return c;
}

}  // namespace

ExperimentPlan loadExperimentPlan(const std::string& path,
                                  const std::vector<std::string>& overrides) {
    YamlNode root = YamlNode::loadFile(path);
    for (const std::string& o : overrides) root.applyOverride(o);
    return loadExperimentPlan(root);
}

ExperimentPlan loadExperimentPlan(const YamlNode& root) {
    ExperimentPlan plan{loadExperiment(root), std::nullopt, {}, {}};
    const ExperimentKeys& keys = getExperimentKeys();
    if (auto control = root.find(keys.control)) plan.control = loadControl(root, *control);
    if (auto comparisons = root.find(keys.comparisons)) {
        if (!plan.control)
            comparisons->fail(keys.comparisons + " need a control case (" + keys.control + ":)");
        for (const YamlNode& c : comparisons->elements())
            plan.comparisons.push_back(parseComparison(c, plan.main));
    }
    if (auto references = root.find(keys.references))
        plan.references = parseReferences(*references);
    return plan;
}

Experiment loadExperimentFile(const std::string& path, const std::vector<std::string>& overrides) {
    YamlNode root = YamlNode::loadFile(path);
    for (const std::string& o : overrides) root.applyOverride(o);
    return loadExperiment(root);
}

}  // namespace atb::io
