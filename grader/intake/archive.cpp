#include "intake/archive.hpp"

#include "intake/entry_name.hpp"
#include "messages/translate.hpp"

#include <archive.h>
#include <archive_entry.h>

#include <fcntl.h>
#include <locale.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <system_error>

namespace grader {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string text) {
    for (char& c : text) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return text;
}

bool ends_with(const std::string& text, const std::string& end) {
    return text.size() > end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

constexpr const char* suffixes[] = {".tar.gz", ".tgz", ".tar", ".zip"};

// An entry's name as a path inside the unpacking folder, or why it may not be one. Windows tools
// write `\` between folders; "." and empty parts mean nothing.
std::optional<fs::path> inside_path(const std::string& entry, const unpack_limits& limits, std::string& why) {
    std::string name = entry;
    for (char& c : name) c = c == '\\' ? '/' : c;
    if (name.empty()) return why = tr("an entry without a name"), std::nullopt;
    if (name[0] == '/' || (name.size() > 1 && name[1] == ':'))
        return why = tr("{0}: an absolute path (an entry must lie inside the archive's folder)", {entry}),
               std::nullopt;
    fs::path relative;
    std::size_t parts = 0;
    for (std::size_t begin = 0; begin <= name.size();) {
        std::size_t end = name.find('/', begin);
        if (end == std::string::npos) end = name.size();
        const std::string part = name.substr(begin, end - begin);
        begin = end + 1;
        if (part.empty() || part == ".") continue;
        if (part == "..")
            return why = tr("{0}: goes up out of the archive's folder (..)", {entry}), std::nullopt;
        if (part.size() > 255) return why = tr("{0}: a name longer than 255 bytes", {entry}), std::nullopt;
        relative /= part;
        if (++parts > limits.depth)
            return why = entry + ": " +
                         plural(static_cast<long long>(limits.depth),
                                "nested more than {0} folder deep|nested more than {0} folders deep"),
                   std::nullopt;
    }
    return relative; // empty for the archive's own folder ("./")
}

struct archive_closer {
    void operator()(archive* a) const { archive_read_free(a); }
};

// libarchive hands a name over in the character set of the thread's locale, and loses a name marked
// as UTF-8 (a zip's bit 11, a pax header) that this set cannot hold: in the C locale the grader
// runs in, every Cyrillic name of a Moodle download was lost. While an archive is read, the
// thread's character set is UTF-8, whatever the process's locale: names marked as UTF-8 come as they
// are, names without a mark as their bytes (libarchive converts nothing then), and entry_name
// makes UTF-8 of both. Only LC_CTYPE, and only this thread: nothing else sees it.
class utf8_names {
  public:
    utf8_names() : before_(utf8() ? uselocale(utf8()) : locale_t{}) {}
    ~utf8_names() {
        if (before_) uselocale(before_);
    }
    utf8_names(const utf8_names&) = delete;
    utf8_names& operator=(const utf8_names&) = delete;

    // False where the machine has no UTF-8 locale at all (Debian and Fedora ship C.UTF-8, glibc
    // itself since 2.35).
    static bool available() { return utf8() != locale_t{}; }

  private:
    static locale_t utf8() {
        static const locale_t made = [] {
            for (const char* name : {"C.UTF-8", "C.utf8", "en_US.UTF-8", "en_US.utf8"})
                if (const locale_t l = newlocale(LC_CTYPE_MASK, name, locale_t{})) return l;
            return locale_t{};
        }();
        return made;
    }
    locale_t before_;
};

// The first part of an entry's path, when it lies inside the archive: in a class's download, the
// student's folder or file it belongs to.
entry_problem top_of(const std::string& name, bool folder) {
    std::string path = name;
    for (char& c : path) c = c == '\\' ? '/' : c;
    if (path.empty() || path[0] == '/' || (path.size() > 1 && path[1] == ':')) return {"", folder, ""};
    std::size_t begin = 0;
    while (path.compare(begin, 2, "./") == 0) begin += 2;
    const std::size_t end = path.find('/', begin);
    const std::string top = path.substr(begin, end - begin);
    if (top.empty() || top == "..") return {"", folder, ""};
    return {top,
            folder || (end != std::string::npos && path.find_first_not_of('/', end) != std::string::npos),
            ""};
}

struct unpacker {
    archive* in;
    const fs::path& into;
    const unpack_limits& limits;
    const unpack_limits* each; // a class's download: the limits of each top; null for a student's archive
    unpack_result result;

    struct tally {
        std::uint64_t bytes = 0;
        std::size_t files = 0;
        bool refused = false;
    };
    tally whole;
    std::map<std::string, tally> tops;
    entry_problem current; // the entry being unpacked: its top
    tally* own = nullptr;  // its top's, in a download

    // What stops an entry. In a student's archive, the whole archive is refused; in a class's
    // download only the entry's top, unless `whole` (the download's own limits, the disk).
    struct refusal {
        std::string problem;
        bool whole = false;
    };
    using outcome = std::optional<refusal>;

    std::string error_text() const {
        const char* text = archive_error_string(in);
        return text ? text : tr("unreadable");
    }

    bool refuse(std::string problem) {
        result.ok = false;
        result.problem = std::move(problem);
        return false;
    }

    outcome skip(std::string why) {
        result.skipped.push_back(std::move(why));
        return std::nullopt;
    }

    outcome make_folders(const fs::path& folder, const std::string& name) {
        std::error_code error;
        fs::create_directories(into / folder, error);
        if (error || !fs::is_directory(into / folder))
            return refusal{tr("{0}: cannot be made a folder (a file of that name comes before it)", {name})};
        return std::nullopt;
    }

    outcome write_file(const fs::path& relative, const std::string& name) {
        if (++result.files > limits.files)
            return refusal{plural(static_cast<long long>(limits.files),
                                  "holds more than {0} file|holds more than {0} files"),
                           true};
        if (own && ++own->files > each->files)
            return refusal{current.top + ": " +
                           plural(static_cast<long long>(each->files),
                                  "holds more than {0} file|holds more than {0} files")};
        if (!relative.parent_path().empty())
            if (outcome o = make_folders(relative.parent_path(), name)) return o;
        // O_EXCL: a second entry of one name is refused, not written over the first; O_NOFOLLOW:
        // nothing here is a link, since links are never made, but say so to the kernel too.
        const int fd =
            ::open((into / relative).c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
        if (fd < 0)
            return errno == EEXIST
                       ? refusal{tr("{0}: two entries of this name", {name})}
                       : refusal{tr("{0}: cannot be written: {1}", {name, std::strerror(errno)}), true};
        char buffer[64 * 1024];
        outcome problem;
        while (!problem) {
            const la_ssize_t n = archive_read_data(in, buffer, sizeof buffer);
            if (n == 0) break;
            if (n < 0) {
                problem = refusal{tr("{0}: damaged or encrypted ({1})", {name, error_text()})};
                break;
            }
            whole.bytes += static_cast<std::uint64_t>(n);
            if (whole.bytes > limits.total_bytes)
                problem = refusal{
                    tr("unpacks to more than {0} MiB", {std::to_string(limits.total_bytes >> 20)}), true};
            else if (own && (own->bytes += static_cast<std::uint64_t>(n)) > each->total_bytes)
                problem =
                    refusal{current.top + ": " +
                            tr("unpacks to more than {0} MiB", {std::to_string(each->total_bytes >> 20)})};
            for (la_ssize_t done = 0; !problem && done < n;) {
                const ssize_t w = ::write(fd, buffer + done, static_cast<std::size_t>(n - done));
                if (w < 0 && errno == EINTR) continue;
                if (w <= 0)
                    problem = refusal{tr("{0}: cannot be written: {1}", {name, std::strerror(errno)}), true};
                else
                    done += w;
            }
        }
        ::close(fd);
        std::error_code error;
        if (problem && each)
            fs::remove(into / relative, error); // a download's other files stay: not this half
        return problem;
    }

    outcome unpack_entry(archive_entry* e, const std::string& name) {
        std::string why;
        const std::optional<fs::path> relative = inside_path(name, limits, why);
        if (!relative) return refusal{why};
        if (archive_entry_hardlink(e)) return skip(tr("{0}: a hard link", {name}));
        switch (archive_entry_filetype(e)) {
        case AE_IFDIR:
            return relative->empty() ? std::nullopt : make_folders(*relative, name);
        case AE_IFREG:
            if (relative->empty()) return refusal{tr("{0}: a file without a name", {name})};
            return write_file(*relative, name);
        case AE_IFLNK:
            return skip(tr("{0}: a symbolic link", {name}));
        default:
            return skip(tr("{0}: not a file or a folder", {name}));
        }
    }

    // Whether to go on with the next entry; `number` counts from 1.
    bool entry(archive_entry* e, std::size_t number) {
        const char* raw = archive_entry_pathname(e);
        if (!raw) { // marked as UTF-8 and not UTF-8: nothing of the name is left to show or to decode
            const std::string n = std::to_string(number);
            skip(utf8_names::available()
                     ? tr("entry {0}: a name that cannot be read (not UTF-8, though the archive says it is)",
                          {n})
                     : tr("entry {0}: a name that cannot be read (in UTF-8, and this machine has no UTF-8 "
                          "locale, such as C.UTF-8, to read it with)",
                          {n}));
            return true;
        }
        const std::string name = entry_name(raw);
        current = top_of(name, archive_entry_filetype(e) == AE_IFDIR);
        own = each && !current.top.empty() ? &tops[current.top] : nullptr;
        if (own && own->refused) return true; // the rest of a refused student's entries stay packed
        outcome o = unpack_entry(e, name);
        if (!o) return true;
        if (!each || o->whole) return refuse(std::move(o->problem));
        if (own) own->refused = true;
        result.refused.push_back({current.top, current.top_folder, std::move(o->problem)});
        return true;
    }

    unpack_result run(const fs::path& archive_file) {
        if (archive_read_open_filename(in, archive_file.c_str(), 64 * 1024) != ARCHIVE_OK) {
            refuse(tr("not a .zip or .tar.gz the grader can read ({0})", {error_text()}));
            return result;
        }
        archive_entry* e = nullptr;
        int status;
        std::size_t read = 0;
        std::string last;
        while ((status = archive_read_next_header(in, &e)) == ARCHIVE_OK || status == ARCHIVE_WARN) {
            if (!entry(e, ++read)) return result;
            if (const char* name = archive_entry_pathname(e)) last = entry_name(name);
        }
        if (status != ARCHIVE_EOF) {
            const std::string why = tr("damaged ({0})", {error_text()});
            if (!each || read == 0) {
                refuse(why);
                return result;
            }
            result.refused.push_back(
                {"", true, tr("the rest of the download, after {0}, cannot be read: {1}", {last, why})});
        }
        result.ok = true;
        return result;
    }
};

unpack_result unpack(const fs::path& archive_file, const fs::path& into, const unpack_limits& limits,
                     const unpack_limits* each) {
    const utf8_names utf8;
    const std::unique_ptr<archive, archive_closer> in(archive_read_new());
    // Only the formats students hand in: every other reader libarchive has is code a hostile file
    // could reach for nothing.
    archive_read_support_format_zip(in.get());
    archive_read_support_format_tar(in.get());
    archive_read_support_filter_gzip(in.get());
    return unpacker{in.get(), into, limits, each, {}, {}, {}, {}, nullptr}.run(archive_file);
}

} // namespace

bool is_archive_name(const fs::path& file) {
    const std::string name = lower(file.filename().string());
    for (const char* suffix : suffixes)
        if (ends_with(name, suffix)) return true;
    return false;
}

std::string archive_stem(const fs::path& file) {
    const std::string name = file.filename().string();
    for (const char* suffix : suffixes)
        if (ends_with(lower(name), suffix)) return name.substr(0, name.size() - std::strlen(suffix));
    return name;
}

unpack_result unpack_archive(const fs::path& archive_file, const fs::path& into,
                             const unpack_limits& limits) {
    return unpack(archive_file, into, limits, nullptr);
}

unpack_result unpack_download(const fs::path& archive_file, const fs::path& into, const unpack_limits& whole,
                              const unpack_limits& each) {
    return unpack(archive_file, into, whole, &each);
}

} // namespace grader
