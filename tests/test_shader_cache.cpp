// The kept Mesa shaders (grader/core/shader_cache.hpp): a child gets the kept entries, and of what
// it leaves in its folder only Mesa's entries are kept: not links, pipes, huge files or other names.

#include "core/shader_cache.hpp"

#include "support/files.hpp"
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct folder : test_support::temp_folder {
    folder() : temp_folder("skinning-shader-cache") {}
};

using test_support::read_file;

const std::string entry_name(38, 'a');

void write(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
}

TEST(ShaderCache, KeepsWhatAChildAddedAndLendsItToTheNext) {
    const folder store, first, second;
    const grader::shader_cache cache(store.path / "key");
    const fs::path lent = cache.lend(first.path, -1);
    write(lent / "mesa_shader_cache/0f" / entry_name, "compiled");
    cache.keep_new(lent);
    EXPECT_EQ(read_file(store.path / "key/mesa_shader_cache/0f" / entry_name), "compiled");
    const fs::path again = cache.lend(second.path, -1);
    EXPECT_EQ(read_file(again / "mesa_shader_cache/0f" / entry_name), "compiled");
}

TEST(ShaderCache, KeepsNothingButMesasEntries) {
    const folder store, child, outside;
    const grader::shader_cache cache(store.path / "key");
    const fs::path lent = cache.lend(child.path, -1);
    const fs::path group = lent / "mesa_shader_cache/1a";
    write(outside.path / "secret", "the reference's answers");
    fs::create_directories(group);
    fs::create_symlink(outside.path / "secret", group / std::string(38, 'b')); // a link to elsewhere
    ASSERT_EQ(mkfifo((group / std::string(38, 'c')).c_str(), 0600), 0);        // would block a reader
    std::ofstream(group / std::string(38, 'd')).close();
    fs::resize_file(group / std::string(38, 'd'), grader::shader_cache::largest_entry + 1); // too large
    write(group / "index", "not an entry");                                                 // not Mesa's name
    write(lent / "mesa_shader_cache/zz" / entry_name, "not a group");                       // not a hex group
    fs::create_directory_symlink(outside.path, lent / "mesa_shader_cache/2b");              // a linked group
    write(outside.path / entry_name, "behind a linked group");
    write(group / std::string(38, 'e'), "an entry");

    cache.keep_new(lent);
    std::vector<std::string> kept;
    for (const auto& item : fs::recursive_directory_iterator(store.path / "key"))
        if (!item.is_directory()) kept.push_back(fs::relative(item.path(), store.path / "key").string());
    EXPECT_EQ(kept, std::vector<std::string>{"mesa_shader_cache/1a/" + std::string(38, 'e')});
}

TEST(ShaderCache, TheStoreIsTheGradersAlone) {
    const folder store;
    const grader::shader_cache cache(store.path / "key");
    struct stat status {};
    ASSERT_EQ(stat((store.path / "key").c_str(), &status), 0);
    EXPECT_EQ(status.st_mode & 0777, 0700u);
}

} // namespace
