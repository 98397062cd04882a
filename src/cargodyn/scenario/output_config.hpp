// The [output] table, read alike by every run (the cargo alone, the truck alone, a coupled run):
// one set of keys, defaults and ranges (docs/scenario-reference.md).
#pragma once

#include "cargodyn/scenario/table_reader.hpp"

#include <optional>

namespace cargodyn::scenario {

struct OutputConfig {
    double frames_per_second = 20.0;   ///< VTK particle frames; 0 = none
    /// timeseries.csv rows; absent: the run's own default (samples_per_second())
    std::optional<double> samples_per_second;
    bool figures = true;               ///< PNG figures at the end of the run
    int csv_precision = 10;            ///< significant digits of every CSV file

    bool operator==(const OutputConfig&) const = default;
};

/// Rows per second: the scenario's, else 1000 for a cargo alone (a sloshing period is ~1 s and
/// contact peaks are short) and 500 for a vehicle run (the truck's slowest modes are ~1 Hz, and
/// the summary's sampled peaks were calibrated at this rate).
inline double samples_per_second(const OutputConfig& o, bool vehicle_run) {
    return o.samples_per_second.value_or(vehicle_run ? 500.0 : 1000.0);
}

/// Read [output]; every key optional.
inline OutputConfig read_output(TableReader r) {
    OutputConfig o;
    o.frames_per_second = r.number("frames_per_second", o.frames_per_second, Range::non_negative("1/s"));
    if (r.has("samples_per_second"))
        o.samples_per_second = r.number("samples_per_second", Range{0.0, 1e5, true, false, "1/s"});
    o.figures = r.boolean("figures", o.figures);
    o.csv_precision = static_cast<int>(r.integer("csv_precision", o.csv_precision, 3, 17));
    r.finish();
    return o;
}

}  // namespace cargodyn::scenario
