#include "plot/run_plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <set>

#include "io/column_units.h"
#include "plot/column_labels.h"

namespace atb::plot {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Runs up to this long are plotted against time in ms (the report's Figs. 16, 18-20 use ms).
constexpr double kLongestRunInMilliseconds_s = 2.0;

using Transform = std::function<double(double)>;
// A case's transform of a column (a metric's relative_to_initial needs the case's own start).
using TransformFor = std::function<Transform(const ResultTable&)>;

struct TimeAxis {
    double factor = 1;
    std::string label = "time (s)";
};

TimeAxis makeTimeAxis(const ResultTable& t) {
    const std::vector<double>& time = t.getValues("time");
    if (!time.empty() && time.back() <= kLongestRunInMilliseconds_s) return {1000, "time (ms)"};
    return {};
}

struct Cases {
    const RunData& run;
    TimeAxis axis;
};

Series makeTimeSeries(const ResultTable& t, const std::string& column, const TimeAxis& axis,
                      const Transform& transform = {}) {
    Series s;
    for (double v : t.getValues("time")) s.x.push_back(v * axis.factor);
    for (double v : t.getValues(column)) s.y.push_back(transform ? transform(v) : v);
    return s;
}

// The column of the case, and of the control dashed in the same colour when it has the column.
void addCaseColumn(Panel& panel, const Cases& c, const std::string& column,
                   const std::string& title, const TransformFor& transformFor = {}) {
    const int color = 1 + static_cast<int>(std::count_if(
                              panel.series.begin(), panel.series.end(),
                              [](const Series& s) { return s.style != SeriesStyle::DashedLine; }));
    const bool withControl = c.run.control && c.run.control->hasColumn(column);
    const auto transform = [&](const ResultTable& t) {
        return transformFor ? transformFor(t) : Transform();
    };
    Series s = makeTimeSeries(c.run.main, column, c.axis, transform(c.run.main));
    s.title = title.empty() ? c.run.name : title;
    s.color = color;
    panel.series.push_back(std::move(s));
    if (!withControl) return;
    Series k = makeTimeSeries(*c.run.control, column, c.axis, transform(*c.run.control));
    k.title = title.empty() ? c.run.control_name : title + ", control";
    k.style = SeriesStyle::DashedLine;
    k.color = color;
    panel.series.push_back(std::move(k));
}

Panel makeTimePanel(const Cases& c, const std::vector<std::string>& columns,
                    const std::string& y_label, const std::string& title = "") {
    Panel p;
    p.title = title;
    p.x_label = c.axis.label;
    p.y_label = y_label;
    for (const std::string& column : columns)
        addCaseColumn(p, c, column, describeColumn(column).quantity);
    return p;
}

// The columns "<prefix><object>.<leaf>" of the case: the objects in column order.
std::vector<std::string> findObjects(const ResultTable& t, const std::string& prefix,
                                     const std::string& leaf) {
    std::vector<std::string> objects;
    for (const std::string& c : t.columns) {
        if (c.rfind(prefix, 0) != 0 || c.size() <= prefix.size() + leaf.size() + 1) continue;
        if (c.compare(c.size() - leaf.size() - 1, leaf.size() + 1, "." + leaf) != 0) continue;
        const std::string object =
            c.substr(prefix.size(), c.size() - prefix.size() - leaf.size() - 1);
        if (std::find(objects.begin(), objects.end(), object) == objects.end())
            objects.push_back(object);
    }
    return objects;
}

std::string makeUnitLabel(const std::string& quantity, const std::string& column) {
    return formatAxisLabel({quantity, io::findColumnUnit(column)});
}

// --- metrics -----------------------------------------------------------------------------------

// The metric's view of its quantity: relative to the start and scaled as the metric is.
Transform makeMetricTransform(const MetricMark& m, const ResultTable& t) {
    const std::vector<double>& v = t.getValues(m.quantity);
    const double initial = m.relative_to_initial && !v.empty() ? v.front() : 0;
    return [initial, scale = m.scale](double x) { return scale * (x - initial); };
}

std::string describeMetricView(const MetricMark& m) {
    const ColumnLabel label = describeColumn(m.quantity);
    std::string quantity = label.quantity + (m.relative_to_initial ? " from its start" : "");
    std::string unit = label.unit;
    const double magnitude = std::abs(m.scale);
    if (magnitude == 1000 && unit == "m")
        unit = "mm";
    else if (magnitude != 1)
        unit = (unit.empty() ? "" : unit + " x ") + std::to_string(magnitude);
    if (m.scale < 0) quantity += ", sign reversed";
    return formatAxisLabel({quantity, unit});
}

double interpolateAt(const std::vector<double>& x, const std::vector<double>& y, double at) {
    for (std::size_t i = 1; i < x.size(); ++i)
        if (x[i] >= at) return y[i - 1] + (y[i] - y[i - 1]) * (at - x[i - 1]) / (x[i] - x[i - 1]);
    return kNaN;
}

// The time (s) the metric is read at on the case's curve, NaN if it never is.
double findMarkTime(const MetricMark& m, const ResultTable& t) {
    const std::vector<double>& time = t.getValues("time");
    if (m.kind == MetricMark::Kind::At) return m.at_s;
    if (m.kind == MetricMark::Kind::When) {
        if (!t.hasColumn(m.condition_quantity)) return kNaN;
        const std::vector<double>& c = t.getValues(m.condition_quantity);
        for (std::size_t i = 0; i < c.size(); ++i)
            if (m.rises_above ? c[i] > m.threshold : c[i] < m.threshold) return time[i];
        return kNaN;
    }
    const Transform f = makeMetricTransform(m, t);
    const std::vector<double>& v = t.getValues(m.quantity);
    std::size_t best = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
        if (m.kind == MetricMark::Kind::PeakMax ? f(v[i]) > f(v[best]) : f(v[i]) < f(v[best]))
            best = i;
    return v.empty() ? kNaN : time[best];
}

// The report's value of a difference comparison drawn as an arrow from the control's curve at
// the metric's time to where the case would be: control minus the reference.
void addReferenceArrows(Panel& p, const Cases& c, const MetricMark& m, const Series& control) {
    if (m.kind != MetricMark::Kind::At) return;
    for (const ComparisonMark& k : c.run.comparisons) {
        if (k.difference_of != m.name || !k.reference) continue;
        const double x = m.at_s * c.axis.factor;
        const double y = interpolateAt(control.x, control.y, x);
        if (!std::isfinite(y)) continue;
        const std::string text = k.reference_note.empty() ? "report: " + k.name : k.reference_note;
        p.arrows.push_back({x, y, x, y - *k.reference, text});
    }
}

Plot makeMetricPlot(const Cases& c, const std::vector<const MetricMark*>& marks) {
    const MetricMark& m = *marks.front();
    Panel p;
    p.x_label = c.axis.label;
    p.y_label = describeMetricView(m);
    addCaseColumn(p, c, m.quantity, "",
                  [&m](const ResultTable& t) { return makeMetricTransform(m, t); });
    if (p.series.size() == 2)
        for (const MetricMark* k : marks) addReferenceArrows(p, c, *k, p.series.back());
    Series points;
    points.title = "metrics (summary.json)";
    points.style = SeriesStyle::Points;
    points.color = 7;
    const Series& curve = p.series.front();
    for (const MetricMark* k : marks) {
        const double x = findMarkTime(*k, c.run.main) * c.axis.factor;
        points.x.push_back(x);
        points.y.push_back(interpolateAt(curve.x, curve.y, x));
    }
    p.series.push_back(std::move(points));
    return {"metric_" + makeFileStem(m.quantity),
            c.run.name + ": " + describeColumn(m.quantity).quantity,
            {p}};
}

// One plot per quantity the metrics read (with the same view of it), in the metrics' order.
void addMetricPlots(std::vector<Plot>& plots, const Cases& c) {
    // a time metric ("time when the angle rises above 170 deg") is read off its condition's curve
    std::vector<MetricMark> metrics = c.run.metrics;
    for (MetricMark& m : metrics)
        if (m.quantity == "time" && m.kind == MetricMark::Kind::When)
            m = {m.name,        m.condition_quantity, m.kind, 0, m.condition_quantity,
                 m.rises_above, m.threshold,          false,  1};
    std::vector<std::vector<const MetricMark*>> byQuantity;
    for (const MetricMark& m : metrics) {
        if (m.quantity == "time") continue;
        if (!c.run.main.hasColumn(m.quantity)) continue;
        auto same = std::find_if(byQuantity.begin(), byQuantity.end(), [&](const auto& list) {
            return list.front()->quantity == m.quantity;
        });
        if (same == byQuantity.end())
            byQuantity.push_back({&m});
        else
            same->push_back(&m);
    }
    for (const auto& marks : byQuantity) plots.push_back(makeMetricPlot(c, marks));
}

// --- muscles -----------------------------------------------------------------------------------

std::vector<std::pair<std::string, std::vector<std::string>>> groupMuscles(const RunData& run) {
    std::vector<std::pair<std::string, std::vector<std::string>>> groups;
    for (const std::string& id : findObjects(run.main, "muscle.", "force")) {
        const auto g = run.muscle_groups.find(id);
        const std::string group = g == run.muscle_groups.end() ? "ungrouped" : g->second;
        auto same = std::find_if(groups.begin(), groups.end(),
                                 [&](const auto& e) { return e.first == group; });
        if (same == groups.end())
            groups.push_back({group, {id}});
        else
            same->second.push_back(id);
    }
    return groups;
}

Panel makeMusclePanel(const Cases& c, const std::vector<std::string>& ids, const std::string& leaf,
                      const std::string& title) {
    Panel p;
    p.title = title;
    p.x_label = c.axis.label;
    p.y_label = makeUnitLabel(describeLeaf("muscle.x." + leaf), "muscle.x." + leaf);
    for (const std::string& id : ids) addCaseColumn(p, c, "muscle." + id + "." + leaf, id);
    return p;
}

void addMusclePlots(std::vector<Plot>& plots, const Cases& c) {
    const std::vector<std::string> groupColumns = [&] {
        std::vector<std::string> columns;
        for (const std::string& g : findObjects(c.run.main, "group.", "force"))
            columns.push_back("group." + g + ".force");
        return columns;
    }();
    if (!groupColumns.empty())
        plots.push_back({"group_forces",
                         c.run.name + ": muscle group forces (sum of the group's muscles)",
                         {makeTimePanel(c, groupColumns, "force (N)")}});
    for (const auto& [group, ids] : groupMuscles(c.run)) {
        plots.push_back(
            {"muscles_" + makeFileStem(group),
             c.run.name + ": muscles of " + group,
             {makeMusclePanel(c, ids, "force", "force"),
              makeMusclePanel(c, ids, "recruitment", "recruitment (fraction of motor units)"),
              makeMusclePanel(c, ids, "activation", "activation (active state)")}});
        plots.back().panels[1].legend = plots.back().panels[2].legend = false;  // the first's holds
    }
}

// Every muscle a row; its trace rises while the clasp-knife latch holds it.
void addClaspKnifePlot(std::vector<Plot>& plots, const Cases& c) {
    const std::vector<std::string> ids = findObjects(c.run.main, "muscle.", "latched");
    if (ids.empty()) return;
    Panel p;
    p.x_label = c.axis.label;
    p.y_label = "muscle (raised while latched)";
    p.legend = false;
    int tripped = 0;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const double row = static_cast<double>(ids.size() - 1 - i);
        Series s = makeTimeSeries(c.run.main, "muscle." + ids[i] + ".latched", c.axis,
                                  [row](double latched) { return row + 0.6 * latched; });
        s.color = 1 + static_cast<int>(i % 8);
        tripped += std::any_of(s.y.begin(), s.y.end(), [row](double y) { return y > row + 0.3; });
        p.y_tics.push_back({row, ids[i]});
        p.series.push_back(std::move(s));
    }
    plots.push_back({"clasp_knife",
                     c.run.name + ": clasp-knife reflex, " + std::to_string(tripped) + " of " +
                         std::to_string(ids.size()) + " muscles tripped",
                     {p}});
}

void addForceAnglePlots(std::vector<Plot>& plots, const Cases& c) {
    const std::vector<std::string> ids = findObjects(c.run.main, "muscle.", "force");
    for (const std::string& angle : c.run.included_angles) {
        if (ids.empty() || !c.run.main.hasColumn(angle)) continue;
        Panel p;
        p.x_label = formatAxisLabel(describeColumn(angle));
        p.y_label = "force (N)";
        const auto add = [&](const ResultTable& t, const std::string& id, const std::string& title,
                             SeriesStyle style, int color) {
            const std::string column = "muscle." + id + ".force";
            if (!t.hasColumn(column) || !t.hasColumn(angle)) return;
            p.series.push_back(
                {title, t.getValues(angle), t.getValues(column), {}, {}, {}, style, color});
        };
        for (std::size_t i = 0; i < ids.size(); ++i) {
            add(c.run.main, ids[i], ids[i], SeriesStyle::Line, static_cast<int>(i) + 1);
            if (c.run.control)
                add(*c.run.control, ids[i], ids[i] + ", control", SeriesStyle::DashedLine,
                    static_cast<int>(i) + 1);
        }
        plots.push_back({"force_vs_" + makeFileStem(angle),
                         c.run.name + ": muscle force against " + describeColumn(angle).quantity,
                         {p}});
    }
}

// --- kinematics and the rest -------------------------------------------------------------------

// A panel per leaf group (x|y|z, vx|vy|vz, ...) of the object's columns that exist.
// A panel's quantity and the leaves of its columns.
struct LeafGroup {
    std::string quantity;
    std::vector<std::string> leaves;
};

Plot makeObjectPlot(const Cases& c, const std::string& prefix, const std::string& name,
                    const std::string& title, const std::vector<LeafGroup>& leafGroups) {
    Plot plot{makeFileStem(name), c.run.name + ": " + title, {}};
    for (const auto& [quantity, leaves] : leafGroups) {
        std::vector<std::string> columns;
        for (const std::string& leaf : leaves)
            if (c.run.main.hasColumn(prefix + leaf)) columns.push_back(prefix + leaf);
        if (columns.empty()) continue;
        Panel p;
        p.x_label = c.axis.label;
        p.y_label = makeUnitLabel(quantity, columns.front());
        for (const std::string& column : columns) addCaseColumn(p, c, column, describeLeaf(column));
        plot.panels.push_back(std::move(p));
    }
    return plot;
}

void addKinematicPlots(std::vector<Plot>& plots, const Cases& c) {
    const std::vector<LeafGroup> motion{{"position", {"x", "y", "z"}},
                                        {"velocity", {"vx", "vy", "vz"}},
                                        {"acceleration", {"ax", "ay", "az"}}};
    const LeafGroup angles{"angle", {"yaw_deg", "pitch_deg", "roll_deg"}};
    for (const std::string& s : findObjects(c.run.main, "segment.", "x")) {
        std::vector<LeafGroup> groups = motion;
        groups.push_back(angles);
        plots.push_back(makeObjectPlot(c, "segment." + s + ".", "segment_" + s,
                                       "segment " + s + " (centre of mass relative to the vehicle)",
                                       groups));
    }
    for (const std::string& s : findObjects(c.run.main, "point.", "x"))
        plots.push_back(makeObjectPlot(c, "point." + s + ".", "point_" + s, "point " + s, motion));
    for (const std::string& s : findObjects(c.run.main, "accel.", "resultant_g"))
        plots.push_back(makeObjectPlot(c, "accel." + s + ".", "accelerometer_" + s,
                                       "accelerometer " + s,
                                       {{"acceleration", {"x_g", "y_g", "z_g", "resultant_g"}}}));
    for (const std::string& s : findObjects(c.run.main, "angular.", "wx"))
        plots.push_back(makeObjectPlot(c, "angular." + s + ".", "angular_" + s,
                                       "angular motion " + s + " (segment.reference)",
                                       {{"angular velocity", {"wx", "wy", "wz"}},
                                        {"angular acceleration", {"alx", "aly", "alz"}},
                                        angles}));
    for (const std::string& s : findObjects(c.run.main, "joint_load.", "fx"))
        plots.push_back(makeObjectPlot(
            c, "joint_load." + s + ".", "joint_load_" + s, "joint load " + s + " (joint.axes)",
            {{"force", {"fx", "fy", "fz"}}, {"moment", {"mx", "my", "mz"}}}));
}

std::vector<std::string> findColumnsEnding(const ResultTable& t, const std::string& prefix,
                                           const std::string& leaf) {
    std::vector<std::string> columns;
    for (const std::string& o : findObjects(t, prefix, leaf))
        columns.push_back(prefix + o + "." + leaf);
    return columns;
}

void addPanelIfAny(Plot& plot, const Cases& c, const std::vector<std::string>& columns,
                   const std::string& y_label, const std::string& title) {
    if (!columns.empty()) plot.panels.push_back(makeTimePanel(c, columns, y_label, title));
}

void addJointContactBeltEnergyPlots(std::vector<Plot>& plots, const Cases& c) {
    const ResultTable& t = c.run.main;
    Plot joints{"joint_angles", c.run.name + ": joint angles", {}};
    addPanelIfAny(joints, c, findColumnsEnding(t, "joint.", "angle_deg"), "angle (deg)",
                  "pin joints");
    addPanelIfAny(joints, c, findColumnsEnding(t, "joint.", "flexure_deg"), "flexure (deg)",
                  "ball joints");
    if (!joints.panels.empty()) plots.push_back(std::move(joints));
    Plot contacts{"contacts", c.run.name + ": contact forces", {}};
    addPanelIfAny(contacts, c, findColumnsEnding(t, "contact.", "force"), "normal force (N)",
                  "plane contacts");
    addPanelIfAny(contacts, c, findColumnsEnding(t, "segment_contact.", "force"),
                  "normal force (N)", "segment contacts");
    if (!contacts.panels.empty()) plots.push_back(std::move(contacts));
    Plot belts{"belts", c.run.name + ": belt span tensions", {}};
    addPanelIfAny(belts, c, findColumnsEnding(t, "belt.", "max_force"), "largest span tension (N)",
                  "");
    if (!belts.panels.empty()) plots.push_back(std::move(belts));
    Plot energy{"energy", c.run.name + ": energy", {}};
    std::vector<std::string> columns;
    for (const char* column : {"energy.kinetic", "energy.potential", "energy.muscle_work"})
        if (t.hasColumn(column)) columns.push_back(column);
    addPanelIfAny(energy, c, columns, "energy (J)", "");
    if (!energy.panels.empty()) plots.push_back(std::move(energy));
}

}  // namespace

std::string makeFileStem(const std::string& text) {
    std::string stem = text;
    for (char& ch : stem)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
    return stem;
}

std::vector<Plot> makeRunPlots(const RunData& run) {
    const Cases c{run, makeTimeAxis(run.main)};
    std::vector<Plot> plots;
    addMetricPlots(plots, c);
    addMusclePlots(plots, c);
    addClaspKnifePlot(plots, c);
    addForceAnglePlots(plots, c);
    addKinematicPlots(plots, c);
    addJointContactBeltEnergyPlots(plots, c);
    return plots;
}

}  // namespace atb::plot
