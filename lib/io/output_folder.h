#pragma once
// A result folder that only appears under its real name once it is complete: files are written
// into "<parent>/.<name>.partial/" and the folder is renamed to "<parent>/<name>/" on commit,
// replacing an older result. An interrupted run leaves only the ".partial" folder.

#include <string>

namespace atb::io {

class OutputFolder {
public:
    OutputFolder(const std::string& parent, const std::string& name);

    // Writes `text` to a file in the folder (atomically: temp file, then rename); the name may
    // include a subfolder, e.g. "control/timeseries.csv".
    void writeFile(const std::string& file_name, const std::string& text) const;
    // Moves the folder to its final name and returns that path.
    std::string commit();

    const std::string& getPartialPath() const { return m_partial; }

private:
    std::string m_partial;
    std::string m_final;
};

}  // namespace atb::io
