#include "io/body_loader.h"

#include <map>
#include <set>

#include "io/did_you_mean.h"
#include "io/enum_parse.h"
#include "io/experiment_schema.h"
#include "io/input_error.h"
#include "io/joint_schema.h"
#include "io/physical_limits.h"
#include "io/quantity.h"
#include "io/segment_schema.h"

namespace atb::io {

namespace {

Vector3 scale(const Vector3& v, double factor) {
    return {v[0] * factor, v[1] * factor, v[2] * factor};
}

Vector3 parsePositiveVector3(const YamlNode& node, double factor) {
    const Vector3 v = node.asVector3();
    for (double x : v)
        if (!(x > 0)) node.fail("every component must be > 0");
    return scale(v, factor);
}

// The mass with its unit ("75.3 kg", as the resolved writer gives it so that it reads back
// exactly) or the weight in the file's force unit.
double parseSegmentMass(const YamlNode& node, const UnitSystem& u) {
    const SegmentMassField& f = getSegmentMassField();
    if (node.has(f.weight_key) == node.has(f.key))
        node.fail("give exactly one of " + f.weight_key + " or " + f.key);
    const std::optional<YamlNode> mass = node.find(f.key);
    const YamlNode field = mass ? *mass : node.at(f.weight_key);
    const double kg =
        mass ? parseQuantity(*mass, Dimension::Mass) : field.asDoubleIn(1e-9, 1e9) * u.mass();
    failOnProblem(field, findMassProblem(kg, kMinMass_kg));
    return kg;
}

// The keys of the segment's vectors under `contact_ellipsoid:` (in_ellipsoid) or beside it.
std::vector<std::string> getSegmentVectorKeys(bool in_ellipsoid) {
    std::vector<std::string> keys;
    for (const SegmentVectorField& f : getSegmentVectorFields())
        if (f.in_ellipsoid == in_ellipsoid) keys.push_back(f.key);
    return keys;
}

void parseSegmentVector(const YamlNode& v, const SegmentVectorField& f, const UnitSystem& u,
                        Segment& s) {
    const double factor = getSegmentVectorFactor(f.kind, u);
    Vector3& x = f.upd(s);
    x = f.positive ? parsePositiveVector3(v, factor) : scale(v.asVector3(), factor);
    failOnProblem(v, findSegmentVectorProblem(f, x));
}

std::vector<std::string> getSegmentKeys() {
    const SegmentMassField& mass = getSegmentMassField();
    std::vector<std::string> keys = getFieldKeys(getSegmentLabelFields());
    for (const std::string& k : {mass.weight_key, mass.key, getSegmentEllipsoidKey()})
        keys.push_back(k);
    for (const std::string& k : getSegmentVectorKeys(false)) keys.push_back(k);
    return keys;
}

Segment parseSegment(const YamlNode& node, const UnitSystem& u) {
    node.checkKeys(getSegmentKeys());
    Segment s;
    parseLabels(node, getSegmentLabelFields(), s);
    s.*getSegmentMassField().member = parseSegmentMass(node, u);
    const YamlNode ellipsoid = node.at(getSegmentEllipsoidKey());
    ellipsoid.checkKeys(getSegmentVectorKeys(true));
    for (const SegmentVectorField& f : getSegmentVectorFields()) {
        const YamlNode& parent = f.in_ellipsoid ? ellipsoid : node;
        const std::optional<YamlNode> v =
            f.required ? std::optional<YamlNode>(parent.at(f.key)) : parent.find(f.key);
        if (v) parseSegmentVector(*v, f, u, s);
    }
    return s;
}

// A spring, damping or lock from its field list, in the file's units.
template <class T>
T parseJointNumbers(const YamlNode& node, const std::vector<JointNumberField<T>>& fields,
                    const UnitSystem& u) {
    node.checkKeys(getFieldKeys(fields));
    T value;
    for (const JointNumberField<T>& f : fields) {
        const YamlNode n = node.at(f.key);
        if (f.bound_message.empty()) {
            value.*f.member = n.asDoubleIn(f.lo, f.hi) * f.getFileFactor(u);
            continue;
        }
        const double x = n.asDouble() * f.getFileFactor(u);
        if (!(f.lo_inclusive ? x >= f.lo : x > f.lo) || x > f.hi) n.fail(f.bound_message);
        value.*f.member = x;
    }
    return value;
}

// An E.7 joint function: `{kind: polynomial, rows: [[theta0, c1, ..., cn], ...]}` with theta0 in
// the file's angle unit and c_k in torque units per rad^k (as ATB: the coefficients are per
// radian whatever the angle unit, so only the torque unit converts them), or `{kind: table,
// rows: [[g0, ..., g_n], ...]}` of torques at theta_j = j 180 deg / n. Row i is for the azimuth
// phi_i = -180 deg + i 360 deg / (number of rows).
JointTorqueFunction parseJointFunction(const YamlNode& node, const UnitSystem& u) {
    const JointFunctionFields& k = getJointFunctionFields();
    node.checkKeys({k.kind.key, k.rows_key});
    JointTorqueFunction f;
    parseEnumField(node, k.kind, f);
    const YamlNode rowsNode = node.at(k.rows_key);
    const std::vector<YamlNode> rows = rowsNode.elements();
    if (rows.empty()) rowsNode.fail("needs at least one row (one azimuth)");
    const std::string sizes =
        std::to_string(k.min_row_values) + ".." + std::to_string(k.max_row_values);
    for (const YamlNode& rowNode : rows) {
        const std::vector<YamlNode> values = rowNode.elements();
        if (values.size() < k.min_row_values || values.size() > k.max_row_values)
            rowNode.fail("a row has " + sizes + " values (E.7: |NTHETA| = " + sizes + ")");
        if (values.size() != rows.front().elements().size())
            rowNode.fail("every row must have as many values as the first");
        std::vector<double> row;
        for (const YamlNode& v : values) row.push_back(v.asDouble() * u.torque());
        if (f.kind == JointTorqueFunction::Kind::Polynomial) {
            row[0] = values[0].asDouble() * u.angle_rad;  // theta0 is an angle
            if (row[0] < 0 || row[0] > 3.14159265358979323846)
                values[0].fail("out of range: theta0 must be within [0, 180] deg");
        }
        f.rows.push_back(row);
    }
    f.phi_rows = static_cast<int>(f.rows.size());
    return f;
}

// A restoring torque: its spring, or instead its E.7 function, which replaces the spring.
void parseJointTorque(const YamlNode& node, const JointTorqueField& f, const UnitSystem& u,
                      Joint& j) {
    if (auto function = node.find(f.function_key)) {
        if (auto s = node.find(f.key))
            s->fail("give either " + f.key + " or " + f.function_key +
                    ": the function replaces the spring");
        j.*f.function = parseJointFunction(*function, u);
    } else {
        j.*f.spring = parseJointNumbers(node.at(f.key), getJointSpringFields(), u);
    }
}

std::vector<std::string> getJointKeys() {
    std::vector<std::string> keys = getFieldKeys(getJointLabelFields());
    keys.push_back(getJointTypeField().key);
    for (const JointTorqueField& f : getJointTorqueFields()) {
        keys.push_back(f.key);
        keys.push_back(f.function_key);
    }
    for (const std::string& k : {getJointDampingBlock().key, getJointLockBlock().key})
        keys.push_back(k);
    for (const JointVectorField& f : getJointVectorFields()) keys.push_back(f.key);
    return keys;
}

Joint parseJoint(const YamlNode& node, const UnitSystem& u) {
    node.checkKeys(getJointKeys());
    Joint j;
    parseLabels(node, getJointLabelFields(), j);
    parseEnumField(node, getJointTypeField(), j);
    for (const JointVectorField& f : getJointVectorFields()) {
        const YamlNode v = node.at(f.key);
        j.*f.member = scale(v.asVector3(), f.is_length ? u.length_m : u.angle_rad);
        if (f.is_length) failOnProblem(v, findBodyLengthProblem(j.*f.member));
    }
    for (const JointTorqueField& f : getJointTorqueFields()) {
        if (!f.ball_only || j.type == JointType::Ball) {
            parseJointTorque(node, f, u, j);
            continue;
        }
        for (const std::string& key : {f.key, f.function_key})
            if (auto t = node.find(key)) t->fail("a pin joint has no " + f.key + " spring");
    }
    const auto& damping = getJointDampingBlock();
    j.*damping.member = parseJointNumbers(node.at(damping.key), damping.getFields(), u);
    const auto& lock = getJointLockBlock();
    if (auto n = node.find(lock.key)) j.*lock.member = parseJointNumbers(*n, lock.getFields(), u);
    return j;
}

std::vector<std::string> getSegmentNames(const Body& body) {
    std::vector<std::string> names;
    for (const Segment& s : body.segments) names.push_back(s.name);
    return names;
}

void checkSegmentName(const Body& body, const YamlNode& field) {
    const std::string name = field.asString();
    if (!body.findSegment(name))
        field.fail("unknown segment" + didYouMean(name, getSegmentNames(body)));
}

// Every label of `fields` that names a segment names one of the body's.
template <class T>
void checkSegmentLabels(const Body& body, const YamlNode& node,
                        const std::vector<LabelField<T>>& fields) {
    for (const LabelField<T>& f : fields)
        if (auto n = node.find(f.key); n && f.names_segment) checkSegmentName(body, *n);
}

// The joints form a tree: going from any joint to the joint whose distal segment is its
// proximal one ends at a root, instead of coming back (given at most one joint per distal).
void checkNoLoop(const Body& body, const std::vector<YamlNode>& joints) {
    std::map<std::string, std::size_t> jointByDistal;
    for (std::size_t i = 0; i < body.joints.size(); ++i) jointByDistal[body.joints[i].distal] = i;
    for (std::size_t start = 0; start < body.joints.size(); ++start) {
        std::string path = body.joints[start].distal;
        std::size_t i = start;
        for (std::size_t hops = 0;; ++hops) {
            path += " <- " + body.joints[i].proximal;
            const auto up = jointByDistal.find(body.joints[i].proximal);
            if (up == jointByDistal.end()) break;
            if (hops == body.joints.size())
                joints[start]
                    .at(getMemberKey(getJointLabelFields(), &Joint::proximal))
                    .fail("the joints form a loop (" + path + "): they must form a tree");
            i = up->second;
        }
    }
}

// Each segment is the distal end of at most one joint, names are unique, and every joint and
// mirror names existing segments.
void checkTopology(const Body& body, const YamlNode& root) {
    std::set<std::string> names;
    const BodyListKeys& lists = getBodyListKeys();
    const std::vector<YamlNode> segments = root.at(lists.segments).elements();
    for (std::size_t i = 0; i < segments.size(); ++i) {
        if (!names.insert(body.segments[i].name).second)
            segments[i]
                .at(getMemberKey(getSegmentLabelFields(), &Segment::name))
                .fail("duplicate segment name");
        checkSegmentLabels(body, segments[i], getSegmentLabelFields());
    }
    std::set<std::string> distal, jointNames;
    const std::vector<YamlNode> joints = root.at(lists.joints).elements();
    const std::string& nameKey = getMemberKey(getJointLabelFields(), &Joint::name);
    const std::string& distalKey = getMemberKey(getJointLabelFields(), &Joint::distal);
    for (std::size_t i = 0; i < joints.size(); ++i) {
        const Joint& j = body.joints[i];
        if (!jointNames.insert(j.name).second) joints[i].at(nameKey).fail("duplicate joint name");
        checkSegmentLabels(body, joints[i], getJointLabelFields());
        if (!distal.insert(j.distal).second)
            joints[i].at(distalKey).fail("segment is already the distal segment of another joint");
        if (j.proximal == j.distal)
            joints[i].at(distalKey).fail("a joint must connect two segments");
    }
    checkNoLoop(body, joints);
}

}  // namespace

Body loadBody(const YamlNode& root) {
    const BodyListKeys& lists = getBodyListKeys();
    std::vector<std::string> keys = getFieldKeys(getBodyLabelFields());
    for (const std::string& k : {getUnitsKey(), lists.segments, lists.joints}) keys.push_back(k);
    root.checkKeys(keys);
    const UnitSystem units =
        UnitSystem::parse(root.at(getUnitsKey()),
                          {Dimension::Length, Dimension::Force, Dimension::Time, Dimension::Angle});
    Body body;
    parseLabels(root, getBodyLabelFields(), body);
    body.source_file = root.file();
    for (const YamlNode& s : root.at(lists.segments).elements())
        body.segments.push_back(parseSegment(s, units));
    for (const YamlNode& j : root.at(lists.joints).elements())
        body.joints.push_back(parseJoint(j, units));
    checkTopology(body, root);
    return body;
}

Body loadBodyFile(const std::string& path) { return loadBody(YamlNode::loadFile(path)); }

}  // namespace atb::io
