#pragma once
// A case of tests/submissions/mutants.json made into its two files: the reference's stages.cpp
// and skinning.vert, with the case's `replace` and `edits` applied.

#include "files.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace test_support {

struct edited_files {
    std::map<std::string, std::string> files; // stages.cpp and skinning.vert
    std::vector<std::string> problems;        // edits that did not apply, or applied twice
};

inline edited_files apply_edits(const nlohmann::json& c, const std::filesystem::path& source_dir) {
    edited_files result;
    result.files = {{"stages.cpp", read_file(source_dir / "reference/stages.cpp")},
                    {"skinning.vert", read_file(source_dir / "reference/skinning.vert")}};
    // Kept: items() of the temporary that value() returns would outlive it.
    const nlohmann::json replaced = c.value("replace", nlohmann::json::object());
    for (const auto& [name, text] : replaced.items()) result.files.at(name) = text.get<std::string>();
    for (const nlohmann::json& edit : c.value("edits", nlohmann::json::array())) {
        std::string& text = result.files.at(edit["file"].get<std::string>());
        const std::string from = edit["from"], to = edit["to"];
        const auto at = text.find(from);
        if (at == std::string::npos)
            result.problems.push_back(c["name"].get<std::string>() + ": edit does not apply: " + from);
        else if (text.find(from, at + 1) != std::string::npos)
            result.problems.push_back(c["name"].get<std::string>() + ": edit applies twice: " + from);
        if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    return result;
}

} // namespace test_support
