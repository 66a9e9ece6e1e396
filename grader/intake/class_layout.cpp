#include "intake/class_layout.hpp"

#include "intake/archive.hpp"
#include "messages/translate.hpp"
#include "submission/submission.hpp"

#include <algorithm>
#include <map>
#include <regex>

namespace grader {
namespace fs = std::filesystem;

// Moodle writes "<full name, `_` made spaces>_<participant>_assignsubmission_<plugin>" and then, for
// a folder, nothing (4.x) or "_" (3.x); for a flat file "_<file name>" (mod/assign/classes/downloader.php).
std::optional<platform_name> moodle_name(const std::string& name, bool folder) {
    static const std::regex pattern("([^_]+)_([0-9]+)_assignsubmission_([a-z0-9]+)(?:_(.*))?");
    std::smatch m;
    if (!std::regex_match(name, m, pattern)) return std::nullopt;
    const std::string file = m[4].matched ? m[4].str() : "";
    if (folder != file.empty()) return std::nullopt;
    return platform_name{"moodle", m[1], m[2], file, false};
}

// Canvas writes "<sortable name, lower case, without punctuation>[_LATE]_<user id>_<attachment
// id>_<file name>"; older versions lower-case the whole, "_late_"; under anonymous grading the
// name is left out and the id is "anon_<id>" (lib/content_zipper.rb).
std::optional<platform_name> canvas_name(const std::string& name) {
    static const std::regex pattern("(?:([^_]+)_)?(?:(LATE|late)_)?(anon_[A-Za-z0-9]+|[0-9]+)_([0-9]+)_(.+)");
    std::smatch m;
    if (!std::regex_match(name, m, pattern)) return std::nullopt;
    platform_name n{"canvas", m[1], m[3], m[5], m[2].matched};
    if (!m[2].matched && (n.name == "LATE" || n.name == "late")) n.name.clear(), n.late = true;
    return n;
}

std::string canvas_original_name(const std::string& file) {
    static const std::regex renamed("(.+)-[0-9]+(\\.[^.]+)?");
    std::smatch m;
    return std::regex_match(file, m, renamed) ? m[1].str() + m[2].str() : file;
}

namespace {

// Whose a name in the class folder is, as the platforms name them: their entry without sources,
// and what the file is called in their submission (a platform's flat file).
struct owner {
    class_entry student;
    std::string as;
};

std::optional<owner> owner_of(const fs::path& item, bool folder) {
    const std::string name = item.filename().string();
    if (const auto m = moodle_name(name, folder))
        return owner{{m->name + "_" + m->id, m->name, m->id, "moodle", false, {}, {}}, m->file};
    if (const auto c = folder ? std::nullopt : canvas_name(name))
        return owner{
            {(c->name.empty() ? "" : c->name + "_") + c->id, c->name, c->id, "canvas", c->late, {}, {}},
            canvas_original_name(c->file)};
    if (folder) return owner{{name, name, "", "folder", false, {}, {}}, ""};
    if (is_archive_name(item)) {
        const std::string stem = archive_stem(item);
        return owner{{stem, stem, "", "archive", false, {}, {}}, ""};
    }
    return std::nullopt;
}

} // namespace

class_listing list_class(const fs::path& class_dir, const fs::path& out,
                         const std::vector<entry_problem>& refused) {
    std::error_code error;
    if (!fs::exists(class_dir, error))
        throw grader_error(tr("--class {0}: no such folder", {class_dir.string()}));
    if (!fs::is_directory(class_dir, error))
        throw grader_error(tr("--class {0}: not a folder or an archive", {class_dir.string()}));
    std::map<std::string, class_entry> by_key;
    class_listing listing;
    auto student = [&](owner o) -> class_entry& {
        const bool late = o.student.late;
        class_entry& e = by_key[o.student.key];
        if (e.key.empty()) e = std::move(o.student);
        e.late = e.late || late;
        return e;
    };
    for (const auto& item : fs::directory_iterator(class_dir)) {
        const std::string name = item.path().filename().string();
        if (name.starts_with('.')) continue; // .DS_Store and the like
        if (!out.empty() && fs::equivalent(item.path(), out, error)) continue;
        const bool folder = item.is_directory(error);
        if (!folder && !item.is_regular_file(error)) {
            listing.ignored.push_back(tr("{0} (not a file or a folder)", {name}));
            continue;
        }
        if (std::optional<owner> o = owner_of(item.path(), folder)) {
            const std::string as = o->as;
            student(std::move(*o)).sources.push_back({item.path(), as});
        } else {
            listing.ignored.push_back(
                tr("{0} (a file of nobody's: not an archive, nor named as Moodle or Canvas "
                   "name a student's file)",
                   {name}));
        }
    }
    for (const entry_problem& p : refused) {
        const std::string problem = tr("the class's download: {0}", {p.problem});
        if (std::optional<owner> o = p.top.empty() ? std::nullopt : owner_of(class_dir / p.top, p.top_folder))
            student(std::move(*o)).problems.push_back(problem);
        else
            listing.ignored.push_back(problem);
    }
    for (auto& [key, e] : by_key) {
        std::sort(e.sources.begin(), e.sources.end(),
                  [](const class_source& a, const class_source& b) { return a.path < b.path; });
        listing.entries.push_back(std::move(e));
    }
    std::sort(listing.ignored.begin(), listing.ignored.end());
    if (listing.entries.empty())
        throw grader_error(
            tr("--class {0}: holds no submissions (a folder or an archive per student, or a Moodle "
               "or Canvas download)",
               {class_dir.string()}));
    return listing;
}

} // namespace grader
