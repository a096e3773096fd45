#include <cstdio>
#include <exception>

#include "commands.h"
#include "draw/body_drawing.h"
#include "replay/replay_writer.h"

namespace atb::app {

// Each output is skipped with a note on stderr when it cannot be made (gnuplot or three.js not
// installed): the run's own files are already complete.
std::string writeRunPictures(const std::string& folder) {
    std::string lines;
    try {
        draw::DrawOptions options;
        options.result_folder = folder;
        const std::vector<std::string> files = draw::drawBody(options);
        lines += "  pictures: " + files.at(0) + " (and .svg; atb draw for other times and views)\n";
    } catch (const std::exception& e) {
        std::fprintf(stderr, "atb run: no pictures: %s\n", e.what());
    }
    try {
        lines += "  replay: " + replay::writeReplay({folder, "", {}}) + " (open it in a browser)\n";
    } catch (const std::exception& e) {
        std::fprintf(stderr, "atb run: no replay page: %s\n", e.what());
    }
    return lines;
}

}  // namespace atb::app
