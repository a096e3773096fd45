#pragma once
// The steps of convertDeck (deck_converter.h), one file each, sharing the deck, its units and
// the conversion being built. Internal to lib/deck.

#include <string>
#include <vector>

#include "deck/deck_converter.h"
#include "deck/deck_units.h"

namespace atb::deck {

class FunctionRegistry;

struct ConversionContext {
    const Deck& deck;
    DeckUnits units;
    DeckConversion& out;
    const ConversionOptions& options;

    // Segment `number` (1-based) of B.2, or `vehicle_name` for NSEG+1. Fails at `where`.
    std::string getSegmentName(int number, const CardSource& where, const std::string& field,
                               const std::string& vehicle_name = "") const;
    void note(NoteKind kind, const std::string& topic, const std::string& detail,
              const CardSource& s) const {
        out.report.add(kind, topic, detail, s);
    }
};

void convertBody(const ConversionContext& c);         // B cards -> body, selection
void convertPosture(const ConversionContext& c);      // G cards -> posture
void convertEnvironment(const ConversionContext& c);  // C, D, E, F.1, F.3, F.8 belts
void convertMusculature(const ConversionContext& c);  // F.8 muscles (NF(1) < 0)
void convertSettings(const ConversionContext& c);     // A cards -> loading, simulation
void convertOutputs(const ConversionContext& c);      // H cards -> outputs, metrics

// Metrics (convert_metrics.cpp), each naming the card it came from. The report times are the
// options' or every 100 ms of the run, noted once; a time outside the run fails at A.4.
std::vector<double> calcReportTimes(const ConversionContext& c);
// <name>_accel_peak_g: the peak resultant of accelerometer `name`.
void addAccelerometerMetric(const ConversionContext& c, const std::string& name,
                            const CardSource& source);
// <label>_<x|y|z>_mm_<t>ms: the displacement from the start of columns <column_prefix><x|y|z>.
void addDisplacementMetrics(const ConversionContext& c, const std::vector<double>& times,
                            const std::string& label, const std::string& column_prefix,
                            const CardSource& source);
// <segment>_<yaw|pitch|roll>_deg_<t>ms, relative to the vehicle.
void addAngleMetrics(const ConversionContext& c, const std::vector<double>& times,
                     const std::string& segment, const CardSource& source);
// <segment>_<yaw|pitch|roll>_deg_in_<reference>_<t>ms, in the reference segment's axes.
void addRelativeAngleMetrics(const ConversionContext& c, const std::vector<double>& times,
                             const std::string& segment, const std::string& reference,
                             const CardSource& source);
// <belt>_peak_N: the peak of each belt's largest span tension.
void convertBeltMetrics(const ConversionContext& c);

// F.8 belts (NF(1) >= 0) -> environment.belts, their functions from `functions`.
void convertBelts(const ConversionContext& c, FunctionRegistry& functions);

// An F.8.d belt or muscle point; `vehicle` names the vehicle segment NSEG+1 ("vehicle" for belts,
// "ground" for muscles).
PathPoint convertBeltPoint(const ConversionContext& c, const BeltPointCard& p,
                           const std::string& vehicle);

// A lower-case name from a deck title: letters and digits, runs of others as one '_'.
std::string makeSlug(const std::string& title);

}  // namespace atb::deck
