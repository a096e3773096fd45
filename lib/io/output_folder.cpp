#include "io/output_folder.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace atb::io {

namespace fs = std::filesystem;

OutputFolder::OutputFolder(const std::string& parent, const std::string& name)
    : m_partial((fs::path(parent) / ("." + name + ".partial")).string()),
      m_final((fs::path(parent) / name).string()) {
    fs::remove_all(m_partial);
    fs::create_directories(m_partial);
}

void OutputFolder::writeFile(const std::string& file_name, const std::string& text) const {
    const fs::path target = fs::path(m_partial) / file_name;
    const fs::path temp = target.parent_path() / ("." + target.filename().string() + ".tmp");
    fs::create_directories(target.parent_path());
    {
        std::ofstream out(temp, std::ios::binary);
        out << text;
        if (!out) throw std::runtime_error("cannot write " + temp.string());
    }
    fs::rename(temp, target);
}

std::string OutputFolder::commit() {
    fs::remove_all(m_final);
    fs::rename(m_partial, m_final);
    return m_final;
}

}  // namespace atb::io
