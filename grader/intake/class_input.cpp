#include "intake/class_input.hpp"

#include "intake/archive.hpp"
#include "messages/translate.hpp"
#include "submission/submission.hpp"

namespace grader {
namespace fs = std::filesystem;

class_listing open_class(const fs::path& class_input, const fs::path& out) {
    std::error_code error;
    if (!fs::is_regular_file(class_input, error) || !is_archive_name(class_input))
        return list_class(class_input, out);
    const fs::path into = out / "download";
    const bool made_out = !fs::exists(out, error);
    fs::remove_all(into, error);
    fs::create_directories(into, error);
    if (error) throw grader_error(tr("{0}: cannot be made: {1}", {into.string(), error.message()}));
    // A class's download: room for a few hundred students' archives, each checked again when it
    // is unpacked in turn. A student's folder or file in it may hold what a student's archive may.
    const unpack_limits whole_class{4ull << 30, 100000, 16};
    const unpack_result u = unpack_download(class_input, into, whole_class, unpack_limits{});
    if (!u.ok) { // nothing of it is left: a refused download leaves no reports' folder behind
        fs::remove_all(made_out ? out : into, error);
        throw grader_error("--class " + class_input.string() + ": " + u.problem);
    }
    class_listing listing = list_class(into, out, u.refused);
    for (const std::string& s : u.skipped) listing.ignored.push_back(tr("the class's download: {0}", {s}));
    return listing;
}

} // namespace grader
