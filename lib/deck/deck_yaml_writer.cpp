#include "deck/deck_yaml_writer.h"

#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "io/experiment_schema.h"
#include "io/experiment_writer.h"
#include "io/loading_schema.h"
#include "io/muscle_schema.h"
#include "io/posture_schema.h"
#include "io/segment_schema.h"
#include "io/selection_schema.h"

namespace atb::deck {

namespace {

constexpr std::size_t kColumns = 100;

using Annotations = std::map<std::string, std::string>;  // YAML path -> comment

std::string joinSources(const std::vector<CardSource>& sources) {
    std::string text;
    for (const CardSource& s : sources) text += (text.empty() ? "" : ", ") + s.describe();
    return text;
}

std::string getIndexPath(const std::string& list, std::size_t i) {
    return list + "[" + std::to_string(i) + "]";
}

void annotateList(Annotations& a, const std::string& list, const std::vector<CardSource>& sources) {
    for (std::size_t i = 0; i < sources.size(); ++i)
        a[getIndexPath(list, i)] = sources[i].describe();
}

// The writer puts consecutive muscles of one region and side into one inline file each.
void annotateMuscles(Annotations& a, const YAML::Node& root,
                     const std::vector<CardSource>& sources) {
    const std::string& musculature = io::getExperimentKeys().musculature;
    const std::string& inlineFile = io::getSourceKeys().inline_data;
    std::size_t next = 0;
    const YAML::Node files = root[musculature];
    for (std::size_t f = 0; f < files.size(); ++f) {
        const YAML::Node muscles = files[f][inlineFile][io::getMuscleListKey()];
        for (std::size_t m = 0; m < muscles.size() && next < sources.size(); ++m)
            a[getIndexPath(
                getIndexPath(musculature, f) + "." + inlineFile + "." + io::getMuscleListKey(),
                m)] = sources[next++].describe();
    }
}

Annotations makeAnnotations(const DeckConversion& c, const YAML::Node& root) {
    const DeckProvenance& p = c.provenance;
    const Experiment& e = c.experiment;
    const io::ExperimentKeys& keys = io::getExperimentKeys();
    const io::EnvironmentKeys& env = io::getEnvironmentKeys();
    const std::string environment = keys.environment + ".";
    Annotations a;
    const io::BodyListKeys& body = io::getBodyListKeys();
    const std::string inlineBody = keys.body + "." + io::getSourceKeys().inline_data + ".";
    annotateList(a, inlineBody + body.segments, p.segments);
    for (std::size_t j = 0; j < p.joints.size(); ++j)
        a[getIndexPath(inlineBody + body.joints, j)] = joinSources(p.joints[j]);
    const std::string posture = keys.posture + ".";
    a[posture + io::getPostureKey(&Posture::p_G_base_m)] = p.base_position.describe();
    for (const auto& [segment, source] : p.posture)
        a[posture + io::getPostureKey(&Posture::segments) + "." + segment] = source.describe();
    a[keys.loading + "." + io::getLoadingKey(&Loading::gravity_G_m_per_s2)] = p.gravity.describe();
    a[keys.simulation] = p.simulation.describe();
    for (const auto& [name, source] : p.functions)
        a[environment + env.functions + "." + name] = source.describe();
    for (std::size_t i = 0; i < e.environment.planes.size(); ++i)
        a[getIndexPath(environment + env.planes, i)] =
            p.planes.at(e.environment.planes[i].name).describe();
    annotateList(a, environment + env.contacts, p.contacts);
    annotateList(a, environment + env.segment_contacts, p.segment_contacts);
    annotateList(a, environment + env.belts, p.belts);
    a[environment + env.pulse] = p.pulse.describe();
    annotateMuscles(a, root, p.muscles);
    a[keys.outputs] = "H cards";
    annotateList(a, keys.metrics, p.metrics);
    return a;
}

// Emits a loaded node as it was (flow or block), with the comment of its path after its first
// line: after the first key of a block map, after a flow or scalar value, after a block key.
class AnnotatedEmitter {
public:
    explicit AnnotatedEmitter(const Annotations& a) : m_annotations(a) {}

    // `element`: the node is a sequence element, whose comment its block map places itself.
    void emit(YAML::Emitter& out, const YAML::Node& node, const std::string& path,
              bool element = false) const {
        if (node.IsMap()) return emitMap(out, node, path, element);
        if (node.IsSequence()) return emitSequence(out, node, path);
        if (node.IsScalar())
            out << node.Scalar();
        else
            out << YAML::Null;
    }

private:
    const std::string* find(const std::string& path) const {
        const auto it = m_annotations.find(path);
        return it == m_annotations.end() ? nullptr : &it->second;
    }

    static bool isFlow(const YAML::Node& node) { return node.Style() == YAML::EmitterStyle::Flow; }

    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }

    void emitMap(YAML::Emitter& out, const YAML::Node& node, const std::string& path,
                 bool element) const {
        if (isFlow(node)) out << YAML::Flow;
        out << YAML::BeginMap;
        bool first = true;
        for (const auto& entry : node) {
            const std::string key = entry.first.Scalar();
            const std::string child = join(path, key);
            out << YAML::Key << key << YAML::Value;
            const bool block =
                (entry.second.IsMap() || entry.second.IsSequence()) && !isFlow(entry.second);
            if (block && find(child)) out << YAML::Comment(*find(child));
            emit(out, entry.second, child);
            if (!block && find(child)) out << YAML::Comment(*find(child));
            if (first && element && !isFlow(node) && find(path)) out << YAML::Comment(*find(path));
            first = false;
        }
        out << YAML::EndMap;
    }

    void emitSequence(YAML::Emitter& out, const YAML::Node& node, const std::string& path) const {
        if (isFlow(node)) out << YAML::Flow;
        out << YAML::BeginSeq;
        for (std::size_t i = 0; i < node.size(); ++i) {
            const std::string child = getIndexPath(path, i);
            emit(out, node[i], child, true);
            const bool blockMap = node[i].IsMap() && !isFlow(node[i]);
            if (!blockMap && !isFlow(node) && find(child)) out << YAML::Comment(*find(child));
        }
        out << YAML::EndSeq;
    }

    const Annotations& m_annotations;
};

void appendWrapped(std::string& out, const std::string& first_prefix, const std::string& text) {
    const std::string next_prefix = "#" + std::string(first_prefix.size() + 1, ' ');
    std::string line = "#" + first_prefix;
    std::istringstream words(text);
    bool empty = true;
    for (std::string word; words >> word;) {
        if (!empty && line.size() + 1 + word.size() > kColumns) {
            out += line + "\n";
            line = next_prefix;
            empty = true;
        }
        line += (empty ? "" : " ") + word;
        empty = false;
    }
    out += line + "\n";
}

void appendNotes(std::string& out, const ConversionReport& report, NoteKind kind,
                 const std::string& title) {
    const std::vector<const ConversionNote*> notes = report.getNotes(kind);
    if (notes.empty()) return;
    out += "#\n# " + title + "\n";
    for (const ConversionNote* n : notes)
        appendWrapped(out, "   - ",
                      n->topic + ": " + n->detail + " [" + n->describeSources() + "]");
}

}  // namespace

std::string formatConversionHeader(const DeckConversion& c) {
    std::string out;
    appendWrapped(out, " ",
                  "Converted by atb import-deck from the ATB V.3 deck " + c.experiment.source_file +
                      " (phase 1: what the project's model expresses today). All values SI; the "
                      "comment after an item names the deck card and line it came from. Run it "
                      "with: atb run " +
                      c.experiment.name + ".yaml");
    appendNotes(out, c.report, NoteKind::Exact, "Converted exactly:");
    appendNotes(out, c.report, NoteKind::Approximated, "Approximated (how):");
    appendNotes(out, c.report, NoteKind::Unsupported, "Not converted (the physics it needs):");
    return out;
}

std::string writeDeckExperimentYaml(const DeckConversion& c) {
    const YAML::Node root = YAML::Load(io::writeResolvedExperiment(c.experiment));
    const Annotations annotations = makeAnnotations(c, root);
    YAML::Emitter out;
    AnnotatedEmitter(annotations).emit(out, root, "");
    return formatConversionHeader(c) + out.c_str() + "\n";
}

}  // namespace atb::deck
