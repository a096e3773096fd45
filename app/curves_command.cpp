#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cli_args.h"
#include "commands.h"
#include "io/csv_writer.h"
#include "io/output_location.h"
#include "io/replaceable_file.h"
#include "muscle/curve_tables.h"

namespace atb::app {

namespace {
const char* kHelp =
    "usage: atb curves -o DIR [--no-plots]\n"
    "\n"
    "Writes the report's characteristic curves (Figs. 5-10 and 12, and the mean contraction\n"
    "time) as CSV files into DIR, one file per figure, and plots them into DIR/plots/ (PNG and\n"
    "SVG; --no-plots: not).\n";
}

int curvesCommand(const std::vector<std::string>& args) {
    const CliArgs cli(args, {"-o"}, {"--help", "--no-plots"});
    if (cli.has("--help")) return std::fputs(kHelp, stdout), 0;
    const std::optional<std::string> dir = cli.get("-o");
    if (!dir || !cli.positionals().empty()) throw UsageError("expected -o DIR and nothing else");
    io::prepareOutputDirectory(*dir);
    const std::vector<muscle::CurveTable> tables = muscle::makeCharacteristicCurves();
    // An earlier atb curves' table (the same title line) is replaced; any other file is not, and
    // then none is written.
    const auto getPath = [&](const muscle::CurveTable& table) {
        return (std::filesystem::path(*dir) / table.file_name).string();
    };
    for (const muscle::CurveTable& table : tables)
        io::checkReplaceableFile(getPath(table), "# " + table.title + "\n");
    for (const muscle::CurveTable& table : tables) {
        const std::string path = getPath(table);
        std::ostringstream csv;
        csv << "# " << table.title << '\n';
        io::writeCsv(csv, table.columns, table.rows);
        io::writeReplaceableFile(path, csv.str(), "# " + table.title + "\n");
        std::printf("%s  (%s)\n", path.c_str(), table.title.c_str());
    }
    if (!cli.has("--no-plots")) writePlotsAfter(*dir, "curves");
    return 0;
}

}  // namespace atb::app
