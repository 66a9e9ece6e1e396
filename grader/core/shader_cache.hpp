#pragma once
// Mesa's compiled shaders, kept between the GL children of one runner. llvmpipe compiles every
// shader with LLVM, and each GL child spent about 50 ms of CPU compiling what the last one had
// compiled too: Mesa can keep its compilations on disk, where MESA_SHADER_CACHE_DIR says, but a
// child's folder is new and empty every time, and nothing else of the machine is writable to it.
//
// So each GL child gets a copy of the kept entries in its own folder, and the entries it added are
// kept when it ends. Kept per runner: the key is the libstages.so and the vertex shader it runs,
// so that what one submission's code may write into its copy never reaches another submission's
// children. What is kept back is checked: only regular files of Mesa's layout
// (mesa_shader_cache/<2 hex>/<38 hex>), up to a size, never through a link.

#include <filesystem>

namespace grader {

class shader_cache {
  public:
    static constexpr std::uintmax_t largest_entry = 16u << 20;
    static constexpr int most_entries = 256;

    // Keeps the entries in `store`, made when missing (for the grader's user only).
    explicit shader_cache(std::filesystem::path store);

    // Copies the kept entries into a folder in `child_folder`, given to `user_id` (when it is not
    // -1): the folder to name in MESA_SHADER_CACHE_DIR.
    std::filesystem::path lend(const std::filesystem::path& child_folder, int user_id) const;

    // Keeps the entries that the child added to the folder lent to it.
    void keep_new(const std::filesystem::path& lent) const;

  private:
    std::filesystem::path store_;
};

} // namespace grader
