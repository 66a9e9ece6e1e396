#include "submission/submission.hpp"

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
        throw grader_error(file.string() + ": not found; a submission folder holds " + stages_file + " and " +
                           shader_file);
    return fs::absolute(file);
}

} // namespace

submission find_submission(const fs::path& folder, const fs::path& reports) {
    std::error_code error;
    if (!fs::exists(folder, error)) throw grader_error(folder.string() + ": no such folder");
    if (!fs::is_directory(folder, error))
        throw grader_error(folder.string() + ": not a folder (a submission is a folder with " + stages_file +
                           " and " + shader_file + ")");
    submission s{folder, required(folder, stages_file), required(folder, shader_file), {}};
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
        const fs::path relative = fs::relative(it->path(), folder, error);
        if (relative != stages_file && relative != shader_file)
            s.ignored_files.push_back(relative.generic_string());
    }
    std::sort(s.ignored_files.begin(), s.ignored_files.end());
    return s;
}

submission working_tree_submission(const fs::path& source_dir) {
    return {source_dir,
            required(source_dir / "student", stages_file),
            required(source_dir / "shaders", shader_file),
            {}};
}

} // namespace grader
