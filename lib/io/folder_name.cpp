#include "io/folder_name.h"

#include "io/input_error.h"

namespace atb::io {

std::optional<std::string> findFolderNameProblem(const std::string& name) {
    const std::string rule = "the name is used as a folder name: ";
    if (name.empty()) return rule + "it must not be empty";
    if (name == "." || name == "..") return rule + "'.' and '..' are not folder names";
    for (unsigned char c : name) {
        if (c < 0x20 || c == 0x7f) return rule + "no control characters (NUL, newline, tab, ...)";
        if (c == '/' || c == '\\' || c == ' ') return rule + "no spaces or slashes";
    }
    if (name.size() > kMaxFolderNameBytes)
        return rule + "at most " + std::to_string(kMaxFolderNameBytes) + " bytes, this one has " +
               std::to_string(name.size());
    return std::nullopt;
}

void checkFolderName(const std::string& name, const std::string& what) {
    if (const std::optional<std::string> problem = findFolderNameProblem(name))
        throw InputError(what + " '" + name + "': " + *problem);
}

}  // namespace atb::io
