#include "io/environment_loader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "io/did_you_mean.h"
#include "io/enum_parse.h"
#include "io/environment_schema.h"
#include "io/experiment_schema.h"
#include "io/muscle_schema.h"
#include "io/quantity.h"

namespace atb::io {

namespace {

// A function as read, with the dimensions of its argument and value for checking its uses.
struct TypedFunction {
    NamedFunction named;
    Dimension x_dimension = Dimension::Dimensionless;
    Dimension y_dimension = Dimension::Dimensionless;
};

using FunctionTable = std::map<std::string, TypedFunction>;

void parseUnit(const YamlNode& node, const std::string& key, Dimension& d, double& factor) {
    d = Dimension::Dimensionless;
    factor = 1;
    const std::optional<YamlNode> unit = node.find(key);
    if (unit && !findUnit(unit->asString(), d, factor))
        unit->fail("unknown unit (for example in, mm, m, s, ms, in/s, lbf, N, g)");
}

std::vector<std::pair<double, double>> parseTable(const YamlNode& node, double xs, double ys) {
    std::vector<std::pair<double, double>> points;
    for (const YamlNode& p : node.elements()) {
        const std::vector<YamlNode> xy = p.elements();
        if (xy.size() != 2) p.fail("expected a point [x, F]");
        points.emplace_back(xy[0].asDouble() * xs, xy[1].asDouble() * ys);
        if (points.size() > 1 && !(points.back().first > points[points.size() - 2].first))
            xy[0].fail("table x values must increase");
    }
    if (points.size() < 2) node.fail("a table needs at least two points");
    return points;
}

// c_k x^k with x in file units: c_k,SI = c_k ys / xs^k.
std::vector<double> parsePolynomial(const YamlNode& node, double xs, double ys) {
    std::vector<double> c;
    for (const YamlNode& v : node.elements())
        c.push_back(v.asDouble() * ys / std::pow(xs, c.size()));
    if (c.empty()) node.fail("a polynomial needs at least one coefficient");
    return c;
}

TypedFunction parseFunction(const std::string& name, const YamlNode& node) {
    const FunctionKeys& keys = getFunctionKeys();
    node.checkKeys(keys.getAll());
    TypedFunction t;
    t.named.name = name;
    double xs = 1, ys = 1;
    parseUnit(node, keys.x_unit, t.x_dimension, xs);
    parseUnit(node, keys.y_unit, t.y_dimension, ys);
    Function1D& f = t.named.function;
    const int kinds = node.has(keys.constant) + node.has(keys.table) +
                      node.has(keys.quadratic_table) + node.has(keys.polynomial) +
                      node.has(keys.half_sine);
    if (kinds != 1)
        node.fail("a function needs exactly one of " + keys.constant + ", " + keys.table + ", " +
                  keys.quadratic_table + ", " + keys.polynomial + " or " + keys.half_sine);
    if (auto h = node.find(keys.half_sine)) {
        h->checkKeys({keys.peak, keys.duration});
        f.kind = Function1D::Kind::HalfSine;
        f.constant = h->at(keys.peak).asDouble() * ys;
        f.x_max = h->at(keys.duration).asDouble() * xs;
        if (!(f.x_max > 0)) h->at(keys.duration).fail("must be > 0");
    } else if (auto c = node.find(keys.constant)) {
        f.kind = Function1D::Kind::Constant;
        f.constant = c->asDouble() * ys;
    } else if (auto table = node.find(keys.table)) {
        f.kind = Function1D::Kind::Table;
        f.points = parseTable(*table, xs, ys);
    } else if (auto quadratic = node.find(keys.quadratic_table)) {
        f.kind = Function1D::Kind::QuadraticTable;
        f.points = parseTable(*quadratic, xs, ys);
        if (f.points.size() % 2 == 0)
            quadratic->fail(
                "a quadratic table needs an odd number of points (one quadratic per triple)");
    } else {
        f.kind = Function1D::Kind::Polynomial;
        f.coefficients = parsePolynomial(node.at(keys.polynomial), xs, ys);
        if (auto range = node.find(keys.range)) {
            const std::vector<YamlNode> r = range->elements();
            if (r.size() != 2) range->fail("expected [x_min, x_max]");
            f.x_min = r[0].asDouble() * xs;
            f.x_max = r[1].asDouble() * xs;
            if (!(f.x_max > f.x_min)) range->fail("x_max must exceed x_min");
        }
    }
    return t;
}

FunctionTable parseFunctions(const std::optional<YamlNode>& functions) {
    FunctionTable table;
    if (functions)
        for (const auto& [name, node] : functions->entries())
            table[name] = parseFunction(name, node);
    return table;
}

// A reference to a function of the expected argument and value dimensions.
NamedFunction resolveFunction(const YamlNode& ref, const FunctionTable& table, Dimension x,
                              Dimension y) {
    const std::string name = ref.asString();
    const auto it = table.find(name);
    if (it == table.end()) {
        std::vector<std::string> names;
        for (const auto& [n, f] : table) names.push_back(n);
        ref.fail("unknown function" + didYouMean(name, names) + " (define it under " +
                 getExperimentKeys().environment + "." + getEnvironmentKeys().functions + ")");
    }
    const TypedFunction& t = it->second;
    const bool xOk = t.named.function.kind == Function1D::Kind::Constant || t.x_dimension == x;
    if (!xOk || t.y_dimension != y)
        ref.fail(
            "function '" + name + "' maps " + getDimensionName(t.x_dimension) + " to " +
            getDimensionName(t.y_dimension) + ", but this needs " + getDimensionName(x) + " to " +
            getDimensionName(y) +
            " (a function's x_unit and y_unit give its units; without them it is dimensionless)");
    return t.named;
}

std::string parseSegment(const YamlNode& node, const Body& body, bool vehicleAllowed) {
    const std::string name = node.asString();
    if ((vehicleAllowed && name == "vehicle") || body.findSegment(name)) return name;
    std::vector<std::string> names;
    if (vehicleAllowed) names.push_back("vehicle");
    for (const Segment& s : body.segments) names.push_back(s.name);
    node.fail("unknown segment" + didYouMean(name, names));
}

// A point in the plane's or belt's `unit:`, or without one quantities by parseQuantity's rule.
Vector3 parsePoint(const YamlNode& node, std::optional<double> unit) {
    if (!unit) return parseVector3Quantity(node, Dimension::Length);
    const Vector3 v = node.asVector3();
    return {v[0] * *unit, v[1] * *unit, v[2] * *unit};
}

// The length unit `key` of a plane's corners or a belt's points, if given.
std::optional<double> parseLengthUnit(const YamlNode& node, const std::string& key) {
    const std::optional<YamlNode> unit = node.find(key);
    if (!unit) return std::nullopt;
    const double factor = findUnitFactor(unit->asString(), Dimension::Length);
    if (factor == 0) unit->fail("unknown length unit; known: m, cm, mm, in, ft");
    return factor;
}

// The key of the length unit of a plane's corners (its CornerUnit field).
const std::string& getPlaneCornerUnitKey() {
    for (const PlaneField& f : getPlaneFields())
        if (f.kind == PlaneField::Kind::CornerUnit) return f.key;
    return getPlaneFields().front().key;
}

// A bounded plane's edge rule (ATB F.1.b NX = 0 or > 0).
PlaneEdgeRule parseEdgeRule(const YamlNode& node, bool bounded) {
    if (!bounded)
        node.fail("an edge rule needs a bounded plane (" +
                  getMemberKey(getPlaneFields(), &Plane::bounded) + ": true)");
    return parseEnum(node, getPlaneEdgeRuleNames(), "edge rule");
}

// The corners of `points` in the plane's `unit:`.
void parseCorners(const YamlNode& plane, const YamlNode& points,
                  const std::vector<PlaneCorner>& corners, Plane& p) {
    const std::optional<double> unit = parseLengthUnit(plane, getPlaneCornerUnitKey());
    const std::vector<YamlNode> elements = points.elements();
    if (elements.size() != corners.size()) points.fail("expected three points [P1, P2, P3]");
    for (std::size_t i = 0; i < corners.size(); ++i)
        p.*corners[i].member = parsePoint(elements[i], unit);
}

void parsePlaneField(const YamlNode& plane, const YamlNode& node, const PlaneField& f,
                     const Body& body, Plane& p) {
    using K = PlaneField::Kind;
    switch (f.kind) {
        case K::Name:
            p.*std::get<std::string Plane::*>(f.member) = node.asString();
            break;
        case K::Segment:
            p.*std::get<std::string Plane::*>(f.member) = parseSegment(node, body, true);
            break;
        case K::Corners:
            parseCorners(plane, node, std::get<const std::vector<PlaneCorner>& (*)()>(f.member)(),
                         p);
            break;
        case K::CornerUnit:  // read with the corners
            break;
        case K::Flag:
            p.*std::get<bool Plane::*>(f.member) = node.asBool();
            break;
        case K::EdgeRule:
            p.*std::get<PlaneEdgeRule Plane::*>(f.member) = parseEdgeRule(node, p.bounded);
            break;
    }
}

Plane parsePlane(const YamlNode& node, const Body& body) {
    node.checkKeys(getFieldKeys(getPlaneFields()));
    Plane p;
    for (const PlaneField& f : getPlaneFields())
        if (auto n = findFieldNode(node, f.key, f.required)) parsePlaneField(node, *n, f, body, p);
    return p;
}

// An R or G factor of F.9: a number, or the name of a function of x, within [0, 1] (a
// polynomial is clipped to it when evaluated). An inline number has no name.
NamedFunction parseFactor(const YamlNode& node, const FunctionTable& f, Dimension x) {
    if (node.isNumber()) {
        NamedFunction factor;
        factor.function.constant = node.asDoubleIn(0, 1);
        return factor;
    }
    NamedFunction factor = resolveFunction(node, f, x, Dimension::Dimensionless);
    const Function1D& g = factor.function;
    const bool inRange = std::all_of(g.points.begin(), g.points.end(),
                                     [](const auto& p) { return p.second >= 0 && p.second <= 1; });
    if (!inRange || (g.kind == Function1D::Kind::Constant && !(g.constant >= 0 && g.constant <= 1)))
        node.fail("a factor's values must lie within [0, 1]");
    return factor;
}

// The F.9 `unloading:` block of a contact (x = deflection) or belt (x = strain).
Unloading parseUnloading(const YamlNode& node, const FunctionTable& f, Dimension x) {
    node.checkKeys(getFieldKeys(getUnloadingFields()));
    const std::string& g = getMemberKey(getUnloadingFields(), &Unloading::permanent_set);
    const std::string& r = getMemberKey(getUnloadingFields(), &Unloading::r_factor);
    if (node.has(g) && !node.has(r))
        node.at(g).fail(g + " (G) needs " + r + " (R): without R unloading is elastic");
    Unloading u;
    for (const UnloadingField& k : getUnloadingFields())
        if (auto n = node.find(k.key))
            u.*k.member =
                k.factor ? parseFactor(*n, f, x) : resolveFunction(*n, f, x, Dimension::Force);
    return u;
}

std::string formatBound(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

template <class T>
void parseNumberFields(const YamlNode& node, const std::vector<NumberField<T>>& fields, T& owner) {
    for (const NumberField<T>& k : fields) {
        const std::optional<YamlNode> n = node.find(k.key);
        if (!n) continue;
        if (k.dimension == Dimension::Dimensionless && !k.integer) {
            k.set(owner, n->asDoubleIn(k.lo, k.hi));
            continue;
        }
        const double x = k.integer ? n->asInt() : parseQuantity(*n, k.dimension);
        if (!(k.lo_inclusive ? x >= k.lo : x > k.lo))
            n->fail(std::string("must be ") + (k.lo_inclusive ? ">= " : "> ") + formatBound(k.lo));
        k.set(owner, x);
    }
}

// Each function field by `resolve(node, field)`; a required one must be given.
template <class T, class Resolve>
void parseFunctionFields(const YamlNode& node, const std::vector<FunctionField<T>>& fields,
                         T& owner, Resolve resolve) {
    for (const FunctionField<T>& k : fields)
        if (auto n = findFieldNode(node, k.key, k.required)) k.set(owner, resolve(*n, k));
}

// Each function field by the name of a function of its argument and value dimensions.
template <class T>
void resolveFunctionFields(const YamlNode& node, const std::vector<FunctionField<T>>& fields,
                           T& owner, const FunctionTable& f) {
    parseFunctionFields(node, fields, owner, [&f](const YamlNode& n, const auto& k) {
        return resolveFunction(n, f, k.x, k.y);
    });
}

// The keys of the given field lists, after `keys`.
template <class... Fields>
std::vector<std::string> withFieldKeys(std::vector<std::string> keys, const Fields&... fields) {
    for (const std::vector<std::string>& more : {getFieldKeys(fields)...})
        keys.insert(keys.end(), more.begin(), more.end());
    return keys;
}

// The keys of a contact's force laws (F.1, F.3), shared by plane and segment contacts.
std::vector<std::string> withContactLawKeys(std::vector<std::string> keys) {
    keys.push_back(getUnloadingKey());
    return withFieldKeys(keys, getContactLawFunctionFields(), getContactLawNumberFields());
}

void parseContactLaw(const YamlNode& node, const FunctionTable& f, ContactLaw& c) {
    const std::string& damping = getMemberKey(getContactLawFunctionFields(), &ContactLaw::damping);
    const std::string& rate = getMemberKey(getContactLawFunctionFields(), &ContactLaw::rate_factor);
    if (node.has(damping) != node.has(rate))
        node.fail(damping + " C(d) and " + rate + " h(ddot) go together (F = F(d) + C(d) h(ddot))");
    resolveFunctionFields(node, getContactLawFunctionFields(), c, f);
    if (auto u = node.find(getUnloadingKey()))
        c.unloading = parseUnloading(*u, f, Dimension::Length);
    parseNumberFields(node, getContactLawNumberFields(), c);
}

std::vector<PlaneContact> parseContacts(const YamlNode& node, const Body& body,
                                        const std::vector<Plane>& planes, const FunctionTable& f) {
    const ContactKeys& keys = getContactKeys();
    node.checkKeys(withContactLawKeys({keys.plane, keys.segments}));
    PlaneContact c;
    const YamlNode planeNode = node.at(keys.plane);
    c.plane = planeNode.asString();
    std::vector<std::string> names;
    for (const Plane& p : planes) names.push_back(p.name);
    if (std::find(names.begin(), names.end(), c.plane) == names.end())
        planeNode.fail("unknown plane" + didYouMean(c.plane, names));
    parseContactLaw(node, f, c);
    std::vector<PlaneContact> out;
    for (const YamlNode& s : node.at(keys.segments).elements()) {
        c.segment = parseSegment(s, body, false);
        out.push_back(c);
    }
    return out;
}

// Two different segments (each has its contact ellipsoid, model/body.h), a pair at most once
// in either order.
SegmentContact parseSegmentContact(const YamlNode& node, const Body& body, const FunctionTable& f,
                                   const std::vector<SegmentContact>& earlier) {
    const ContactKeys& keys = getContactKeys();
    node.checkKeys(withContactLawKeys({keys.segment, keys.other_segment}));
    SegmentContact c;
    c.segment = parseSegment(node.at(keys.segment), body, false);
    const YamlNode other = node.at(keys.other_segment);
    c.other_segment = parseSegment(other, body, false);
    if (c.other_segment == c.segment) other.fail("a segment cannot contact itself");
    for (const SegmentContact& e : earlier)
        if ((e.segment == c.segment && e.other_segment == c.other_segment) ||
            (e.segment == c.other_segment && e.other_segment == c.segment))
            other.fail("the pair " + c.segment + "/" + c.other_segment + " is listed twice");
    parseContactLaw(node, f, c);
    return c;
}

// The keys of a belt point's fields that the checks across them name.
struct BeltPointKeys {
    const std::string& friction;
    const std::string& lateral_friction;
    const std::string& on_ellipsoid;
    const std::string& leaves_path;
};

BeltPointKeys getBeltPointKeys() {
    return {getMemberKey(getBeltPointFunctionFields(), &BeltPoint::friction),
            getMemberKey(getBeltPointFunctionFields(), &BeltPoint::lateral_friction),
            getMemberKey(getBeltPointFlagFields(), &BeltPoint::on_ellipsoid),
            getMemberKey(getBeltPointFlagFields(), &BeltPoint::leaves_path)};
}

// A belt point's slip-ring friction mu, taken at 0 (env/belt_force.h): a number >= 0 (no name),
// or the name of a dimensionless function without negative values (a polynomial is not checked).
NamedFunction parseBeltFriction(const YamlNode& node, const FunctionTable& f,
                                const FunctionField<BeltPoint>& k) {
    NamedFunction mu;
    if (node.isNumber()) {
        mu.function.constant = node.asDouble();
    } else {
        mu = resolveFunction(node, f, k.x, k.y);
    }
    const Function1D& g = mu.function;
    const bool negative =
        std::any_of(g.points.begin(), g.points.end(), [](const auto& p) { return p.second < 0; });
    if (negative || (g.kind == Function1D::Kind::Constant && !(g.constant >= 0)))
        node.fail("a friction coefficient must not be negative");
    return mu;
}

// A belt point; on_ellipsoid needs a segment (its contact ellipsoid) and a point off its centre,
// leaves_path a point on_ellipsoid (the wrap test needs its surface normal).
BeltPoint parseBeltPoint(const YamlNode& node, const Body& body, const FunctionTable& f,
                         std::optional<double> unit) {
    const PathPointKeys& keys = getPathPointKeys();
    node.checkKeys(withFieldKeys({keys.segment, keys.position}, getBeltPointFlagFields(),
                                 getBeltPointFunctionFields()));
    BeltPoint p;
    p.segment = parseSegment(node.at(keys.segment), body, true);
    p.p_S_m = parsePoint(node.at(keys.position), unit);
    for (const FlagField<BeltPoint>& k : getBeltPointFlagFields())
        if (auto b = node.find(k.key)) p.*k.member = b->asBool();
    parseFunctionFields(
        node, getBeltPointFunctionFields(), p,
        [&f](const YamlNode& n, const auto& k) { return parseBeltFriction(n, f, k); });
    const BeltPointKeys k = getBeltPointKeys();
    if (p.lateral_friction && !(p.on_ellipsoid && p.friction))
        node.at(k.lateral_friction)
            .fail("needs " + k.on_ellipsoid + ": true and a " + k.friction +
                  " along the belt (the point slides over the ellipsoid)");
    if (p.leaves_path && !p.on_ellipsoid)
        node.at(k.leaves_path)
            .fail("needs " + k.on_ellipsoid +
                  ": true (the belt leaves a point of the ellipsoid's surface)");
    if (!p.on_ellipsoid) return p;
    const Segment* segment = body.findSegment(p.segment);
    if (!segment)
        node.at(keys.segment)
            .fail(k.on_ellipsoid + " needs a body segment (the vehicle has no ellipsoid)");
    if (!calcPointOnEllipsoid(segment->contact_ellipsoid, p.p_S_m))
        node.at(keys.position)
            .fail(k.on_ellipsoid +
                  ": the point is taken from the ellipsoid's centre and must not be zero");
    return p;
}

Belt parseBelt(const YamlNode& node, const Body& body, const FunctionTable& f) {
    const BeltKeys& keys = getBeltKeys();
    node.checkKeys(withFieldKeys({keys.name, keys.unit, keys.points, getUnloadingKey()},
                                 getBeltFunctionFields(), getBeltNumberFields()));
    Belt b;
    b.name = node.at(keys.name).asString();
    resolveFunctionFields(node, getBeltFunctionFields(), b, f);
    if (auto u = node.find(getUnloadingKey()))
        b.unloading = parseUnloading(*u, f, Dimension::Dimensionless);
    parseNumberFields(node, getBeltNumberFields(), b);
    const std::optional<double> unit = parseLengthUnit(node, keys.unit);
    const YamlNode points = node.at(keys.points);
    for (const YamlNode& p : points.elements())
        b.points.push_back(parseBeltPoint(p, body, f, unit));
    if (b.points.size() < 2) points.fail("a belt needs at least two points");
    const BeltPointKeys k = getBeltPointKeys();
    for (std::size_t i : {std::size_t{0}, b.points.size() - 1}) {
        if (b.points[i].friction)
            points.elements()[i]
                .at(k.friction)
                .fail("an end point anchors the belt and cannot slip");
        if (b.points[i].leaves_path)
            points.elements()[i]
                .at(k.leaves_path)
                .fail("an end point anchors the belt and cannot leave its path");
    }
    return b;
}

Vector3 parseDirection(const YamlNode& node) {
    const Vector3 d = node.asVector3();
    const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(norm > 0)) node.fail("the direction must not be zero");
    return {d[0] / norm, d[1] / norm, d[2] / norm};
}

VehiclePulse parsePulse(const YamlNode& node, const FunctionTable& f) {
    node.checkKeys(withFieldKeys({}, getPulseDirectionFields(), getPulseFunctionFields()));
    VehiclePulse p;
    for (const DirectionField<VehiclePulse>& k : getPulseDirectionFields())
        p.*k.member = parseDirection(node.at(k.key));
    resolveFunctionFields(node, getPulseFunctionFields(), p, f);
    return p;
}

}  // namespace

Environment loadEnvironment(const YamlNode& node, const Body& body) {
    const EnvironmentKeys& keys = getEnvironmentKeys();
    node.checkKeys(keys.getAll());
    const FunctionTable functions = parseFunctions(node.find(keys.functions));
    Environment e;
    if (auto planes = node.find(keys.planes))
        for (const YamlNode& p : planes->elements()) e.planes.push_back(parsePlane(p, body));
    if (auto contacts = node.find(keys.contacts))
        for (const YamlNode& c : contacts->elements())
            for (PlaneContact& pc : parseContacts(c, body, e.planes, functions))
                e.contacts.push_back(pc);
    if (auto contacts = node.find(keys.segment_contacts))
        for (const YamlNode& c : contacts->elements())
            e.segment_contacts.push_back(
                parseSegmentContact(c, body, functions, e.segment_contacts));
    if (auto belts = node.find(keys.belts))
        for (const YamlNode& b : belts->elements())
            e.belts.push_back(parseBelt(b, body, functions));
    if (auto pulse = node.find(keys.pulse)) e.pulse = parsePulse(*pulse, functions);
    if (auto fixed = node.find(keys.fixed_segments))
        for (const YamlNode& s : fixed->elements())
            e.fixed_segments.push_back(parseSegment(s, body, false));
    return e;
}

}  // namespace atb::io
