#pragma once
// Archives for tests, written with libarchive: well-formed ones, and the hostile entries a real tool
// would never write (paths that go up, absolute paths, links, one name twice).

#include <archive.h>
#include <archive_entry.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace test_support {

struct archive_item {
    std::string name;
    std::string data; // a file's bytes
    enum kind { file, folder, symlink, hardlink } type = file;
    std::string target = {}; // of a link
};

// tar_gz: pax, names in UTF-8 records where the locale can say what they are, else their bytes
// marked BINARY (as bsdtar and GNU tar write); ustar_gz: an old tar, the names' bytes alone.
enum class archive_kind { zip, tar_gz, ustar_gz };

inline void write_archive(const std::filesystem::path& file, archive_kind kind,
                          const std::vector<archive_item>& items) {
    archive* out = archive_write_new();
    if (kind == archive_kind::zip) {
        archive_write_set_format_zip(out);
    } else {
        if (kind == archive_kind::tar_gz)
            archive_write_set_format_pax_restricted(out);
        else
            archive_write_set_format_ustar(out);
        archive_write_add_filter_gzip(out);
    }
    if (archive_write_open_filename(out, file.c_str()) != ARCHIVE_OK)
        throw std::runtime_error(std::string("cannot write ") + file.string() + ": " +
                                 archive_error_string(out));
    for (const archive_item& item : items) {
        archive_entry* e = archive_entry_new();
        archive_entry_set_pathname(e, item.name.c_str());
        switch (item.type) {
        case archive_item::file:
            archive_entry_set_filetype(e, AE_IFREG);
            archive_entry_set_perm(e, 0644);
            archive_entry_set_size(e, static_cast<la_int64_t>(item.data.size()));
            break;
        case archive_item::folder:
            archive_entry_set_filetype(e, AE_IFDIR);
            archive_entry_set_perm(e, 0755);
            break;
        case archive_item::symlink:
            archive_entry_set_filetype(e, AE_IFLNK);
            archive_entry_set_symlink(e, item.target.c_str());
            break;
        case archive_item::hardlink:
            archive_entry_set_filetype(e, AE_IFREG);
            archive_entry_set_hardlink(e, item.target.c_str());
            break;
        }
        // A warning: a name the locale cannot translate, written as its bytes.
        if (const int status = archive_write_header(out, e); status != ARCHIVE_OK && status != ARCHIVE_WARN)
            throw std::runtime_error("cannot write the entry " + item.name + ": " +
                                     archive_error_string(out));
        if (item.type == archive_item::file && !item.data.empty())
            archive_write_data(out, item.data.data(), item.data.size());
        archive_entry_free(e);
    }
    archive_write_close(out);
    archive_write_free(out);
}

} // namespace test_support
