#include "intake/gather.hpp"

#include "messages/translate.hpp"

#include <map>
#include <system_error>

namespace grader {
namespace fs = std::filesystem;
namespace {

bool holds_archive(const fs::path& folder) {
    std::error_code error;
    for (auto it =
             fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, error);
         !error && it != fs::recursive_directory_iterator(); it.increment(error))
        if (it->is_regular_file(error) && is_archive_name(it->path())) return true;
    return false;
}

// A name in `folder` that is free: `name`, else "name-2", "name-3", ...
fs::path free_name(const fs::path& folder, const std::string& name) {
    std::error_code error;
    fs::path path = folder / name;
    for (int k = 2; fs::exists(path, error); ++k) path = folder / (name + "-" + std::to_string(k));
    return path;
}

struct gatherer {
    const unpack_limits& limits;
    gathered result;
    std::size_t files = 0;
    std::uintmax_t bytes = 0;

    bool fail(std::string problem) {
        if (result.problem.empty()) result.problem = std::move(problem);
        return false;
    }

    bool copy_file(const fs::path& from, const fs::path& to, const std::string& shown) {
        std::error_code error;
        bytes += fs::file_size(from, error);
        if (++files > limits.files)
            return fail(
                shown + ": " +
                plural(static_cast<long long>(limits.files), "more than {0} file|more than {0} files"));
        if (bytes > limits.total_bytes)
            return fail(tr("{0}: more than {1} MiB", {shown, std::to_string(limits.total_bytes >> 20)}));
        fs::create_directories(to.parent_path(), error);
        fs::copy_file(from, to, error);
        return !error || fail(tr("{0}: cannot be copied: {1}", {shown, error.message()}));
    }

    // Regular files only: a link in a student's folder may point anywhere on the machine.
    bool copy_folder(const fs::path& from, const fs::path& to) {
        std::error_code error;
        for (auto it =
                 fs::recursive_directory_iterator(from, fs::directory_options::skip_permission_denied, error);
             !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
            const fs::path relative = fs::relative(it->path(), from, error);
            const std::string shown = from.filename().string() + "/" + relative.generic_string();
            if (it->is_symlink(error)) {
                result.notes.push_back(tr("{0}: a symbolic link, not followed", {shown}));
                if (it->is_directory(error)) it.disable_recursion_pending();
            } else if (it->is_regular_file(error)) {
                if (!copy_file(it->path(), to / relative, shown)) return false;
            } else if (!it->is_directory(error)) {
                result.notes.push_back(tr("{0}: not a file or a folder, left out", {shown}));
            }
        }
        return true;
    }

    bool unpack(const fs::path& archive, const fs::path& into, const std::string& shown) {
        std::error_code error;
        fs::create_directories(into, error);
        const unpack_result u = unpack_archive(archive, into, limits);
        for (const std::string& s : u.skipped)
            result.notes.push_back(tr("{0}: {1}, not unpacked", {shown, s}));
        if (!u.ok) {
            fs::remove_all(into, error); // what a refused archive wrote is not graded
            return fail(shown + ": " + u.problem);
        }
        return true;
    }
};

} // namespace

gathered gather_submission(const class_entry& entry, const fs::path& work, const unpack_limits& limits) {
    std::error_code error;
    if (!entry.problems.empty()) { // part of it was not unpacked: graded, the rest would be a wrong grade
        std::string problem;
        for (const std::string& p : entry.problems) problem += (problem.empty() ? "" : "; ") + p;
        return {work, {}, problem};
    }
    if (entry.sources.size() == 1 && entry.sources[0].as.empty() &&
        fs::is_directory(entry.sources[0].path, error) && !holds_archive(entry.sources[0].path))
        return {entry.sources[0].path, {}, ""};
    gatherer g{limits, {work, {}, ""}};
    fs::remove_all(work, error);
    fs::create_directories(work, error);
    if (error) return g.fail(tr("{0}: cannot be made: {1}", {work.string(), error.message()})), g.result;
    std::map<std::string, int> named; // how many of a platform's flat files have each name
    for (const class_source& s : entry.sources) named[s.as] += s.as.empty() ? 0 : 1;
    for (const class_source& s : entry.sources) {
        const std::string shown = s.path.filename().string();
        bool ok;
        if (fs::is_directory(s.path, error))
            ok = g.copy_folder(s.path, work);
        else if (!s.as.empty()) // a platform's flat file: two of one name each go into a folder of their own
            ok = g.copy_file(s.path, named[s.as] > 1 ? work / shown / s.as : work / s.as, shown);
        else
            ok = g.unpack(s.path, free_name(work, archive_stem(s.path)), shown);
        if (!ok) return g.result;
    }
    // Archives among the copied files (a zip uploaded to Moodle or Canvas, or in a student's
    // folder): listed first, so that what they hold is not unpacked in turn.
    std::vector<fs::path> archives;
    for (auto it = fs::recursive_directory_iterator(work, error);
         !error && it != fs::recursive_directory_iterator(); it.increment(error))
        if (it->is_regular_file(error) && is_archive_name(it->path()) &&
            !fs::is_directory(it->path().parent_path() / archive_stem(it->path()), error))
            archives.push_back(it->path());
    for (const fs::path& a : archives)
        if (!g.unpack(a, free_name(a.parent_path(), archive_stem(a)),
                      fs::relative(a, work, error).generic_string()))
            return g.result;
    return g.result;
}

} // namespace grader
