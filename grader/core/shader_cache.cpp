#include "core/shader_cache.hpp"

#include "base/replace_file.hpp"

#include <cerrno>
#include <fcntl.h>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace grader {
namespace fs = std::filesystem;

namespace {

const char* const layout = "mesa_shader_cache";

bool all_hex(const std::string& name, std::size_t length) {
    return name.size() == length && name.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// The entries under `root` (root/<2 hex>/<38 hex>) as relative paths; anything else is passed over.
// A child may have put links, pipes or devices there: symlink_status never follows them.
std::vector<fs::path> entries(const fs::path& root) {
    std::vector<fs::path> found;
    std::error_code error;
    if (!fs::is_directory(fs::symlink_status(root / layout, error))) return found;
    for (const auto& group : fs::directory_iterator(root / layout, error)) {
        const std::string name = group.path().filename().string();
        if (!all_hex(name, 2) || !fs::is_directory(fs::symlink_status(group.path(), error))) continue;
        for (const auto& entry : fs::directory_iterator(group.path(), error)) {
            if (found.size() >= static_cast<std::size_t>(shader_cache::most_entries)) return found;
            if (all_hex(entry.path().filename().string(), 38) &&
                fs::is_regular_file(fs::symlink_status(entry.path(), error)))
                found.push_back(fs::path(layout) / name / entry.path().filename());
        }
    }
    return found;
}

// The bytes of a regular file, read without following a link or blocking on a pipe that took its
// place; false when it is not one or is too large.
bool read_entry(const fs::path& file, std::string& bytes) {
    const int fd = open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return false;
    struct stat status {};
    bool ok = fstat(fd, &status) == 0 && S_ISREG(status.st_mode) &&
              static_cast<std::uintmax_t>(status.st_size) <= shader_cache::largest_entry;
    if (ok) {
        bytes.resize(static_cast<std::size_t>(status.st_size));
        std::size_t done = 0;
        while (ok && done < bytes.size()) {
            const ssize_t n = read(fd, bytes.data() + done, bytes.size() - done);
            ok = n > 0 || (n < 0 && errno == EINTR);
            if (n > 0) done += static_cast<std::size_t>(n);
        }
    }
    close(fd);
    return ok;
}

} // namespace

shader_cache::shader_cache(fs::path store) : store_(std::move(store)) {
    fs::create_directories(store_);
    fs::permissions(store_, fs::perms::owner_all);
}

fs::path shader_cache::lend(const fs::path& child_folder, int user_id) const {
    const fs::path lent = child_folder / "shader-cache";
    fs::create_directories(lent / layout);
    std::error_code error;
    for (const fs::path& entry : entries(store_)) {
        fs::create_directories((lent / entry).parent_path(), error);
        fs::copy_file(store_ / entry, lent / entry, error);
    }
    if (user_id >= 0) {
        std::vector<fs::path> owned{lent};
        for (const auto& item : fs::recursive_directory_iterator(lent, error)) owned.push_back(item.path());
        for (const fs::path& p : owned)
            if (lchown(p.c_str(), static_cast<uid_t>(user_id), static_cast<gid_t>(user_id)) != 0) break;
    }
    return lent;
}

void shader_cache::keep_new(const fs::path& lent) const {
    std::error_code error;
    std::string bytes;
    for (const fs::path& entry : entries(lent)) {
        if (fs::exists(store_ / entry, error) || !read_entry(lent / entry, bytes)) continue;
        try {
            fs::create_directories((store_ / entry).parent_path());
            write_file(store_ / entry, bytes); // aside, then renamed: two children may add it at once
        } catch (const std::exception&) {
            // Not kept: compiled again next time.
        }
    }
}

} // namespace grader
