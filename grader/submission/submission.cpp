#include "submission/submission.hpp"

#include "messages/translate.hpp"

#include <algorithm>

namespace grader {
namespace fs = std::filesystem;

namespace {

// Absolute: the child processes run in folders of their own, where a relative path would name
// nothing (`grade alice` used to fail stage 3 and the images for want of alice/skinning.vert).
fs::path required(const fs::path& folder, const char* name) {
    const fs::path file = folder / name;
    std::error_code error;
    if (!fs::is_regular_file(file, error))
        throw grader_error(tr("{0}: not found; a submission folder holds {1} and {2}",
                              {file.string(), stages_file, shader_file}));
    return fs::absolute(file);
}

} // namespace

namespace {

// Where a student's copy of a file cannot be: what a Mac adds to a zip (__MACOSX/, ._name), hidden
// folders (.git), and build trees, which may hold copies of the sources.
bool looked_past(const fs::directory_entry& entry) {
    const std::string name = entry.path().filename().string();
    std::error_code error;
    if (entry.is_directory(error))
        return name == "__MACOSX" || name.starts_with('.') ||
               fs::exists(entry.path() / "CMakeCache.txt", error);
    return name.starts_with("._");
}

// Every file named `name` under `folder`, outside what looked_past leaves out, relative and sorted.
std::vector<fs::path> candidates(const fs::path& folder, const char* name, const fs::path& reports) {
    std::vector<fs::path> found;
    std::error_code error;
    for (auto it =
             fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, error);
         !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
        if (looked_past(*it) ||
            (!reports.empty() && it->is_directory(error) && fs::equivalent(it->path(), reports, error))) {
            it.disable_recursion_pending();
            continue;
        }
        if (it->is_regular_file(error) && it->path().filename() == name)
            found.push_back(fs::relative(it->path(), folder, error));
    }
    std::sort(found.begin(), found.end());
    return found;
}

// The one file `name` in `folder`: at its top, or else the only one anywhere inside (a student
// zips a folder, or the whole project).
fs::path located(const fs::path& folder, const char* name, const fs::path& reports) {
    std::error_code error;
    if (fs::is_regular_file(folder / name, error)) return required(folder, name);
    const std::vector<fs::path> found = candidates(folder, name, reports);
    if (found.size() == 1) return fs::absolute(folder / found[0]);
    if (found.empty()) return required(folder, name);
    std::string list;
    for (const fs::path& f : found) list += (list.empty() ? "" : ", ") + f.generic_string();
    throw grader_error(tr(
        "{0}: {1} could be the {2} to grade ({3}); a submission holds one",
        {folder.string(), plural(static_cast<long long>(found.size()), "{0} file|{0} files"), name, list}));
}

// The same for a file a submission may leave out: empty when there is none anywhere.
fs::path located_if_any(const fs::path& folder, const char* name, const fs::path& reports) {
    std::error_code error;
    if (!fs::is_regular_file(folder / name, error) && candidates(folder, name, reports).empty()) return {};
    return located(folder, name, reports);
}

} // namespace

submission find_submission(const fs::path& folder, const fs::path& reports) {
    std::error_code error;
    if (!fs::exists(folder, error)) throw grader_error(tr("{0}: no such folder", {folder.string()}));
    if (!fs::is_directory(folder, error))
        throw grader_error(tr("{0}: not a folder (a submission is a folder with {1} and {2})",
                              {folder.string(), stages_file, shader_file}));
    submission s{folder,
                 located(folder, stages_file, reports),
                 located(folder, shader_file, reports),
                 located_if_any(folder, dq_shader_file, reports),
                 {}};
    // Listed so that a student sees what the grader did not look at (helpers, a second shader...).
    for (auto it =
             fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, error);
         it != fs::recursive_directory_iterator(); it.increment(error)) {
        if (error) break;
        if (it->is_directory(error)) {
            if (!reports.empty() && fs::equivalent(it->path(), reports, error))
                it.disable_recursion_pending();
            continue;
        }
        const fs::path file = fs::absolute(it->path());
        if (file != s.stages_cpp && file != s.vertex_shader && file != s.dq_shader)
            s.ignored_files.push_back(fs::relative(it->path(), folder, error).generic_string());
    }
    std::sort(s.ignored_files.begin(), s.ignored_files.end());
    return s;
}

submission working_tree_submission(const fs::path& source_dir) {
    std::error_code error;
    const fs::path dq = source_dir / "shaders" / dq_shader_file;
    return {source_dir,
            required(source_dir / "student", stages_file),
            required(source_dir / "shaders", shader_file),
            fs::is_regular_file(dq, error) ? fs::absolute(dq) : fs::path(),
            {}};
}

} // namespace grader
