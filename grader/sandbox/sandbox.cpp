#include "sandbox/sandbox.hpp"

#include "messages/translate.hpp"
#include "sandbox/child_process.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace grader {
namespace fs = std::filesystem;

fs::path find_on_path(const char* program) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "/usr/bin:/bin");
    for (std::string dir; std::getline(dirs, dir, ':');)
        if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0)
            return fs::path(dir) / program;
    return {};
}

namespace {

constexpr unsigned user_ids = 100; // more than ever run at once on one machine

// The system folders every program needs, read-only; /bin, /lib and the like are symbolic links
// into /usr on Debian, and are made so inside too.
std::vector<std::string> system_view() {
    std::vector<std::string> args{"--ro-bind", "/usr", "/usr", "--ro-bind", "/etc", "/etc"};
    for (const char* top : {"/bin", "/sbin", "/lib", "/lib32", "/lib64"}) {
        std::error_code error;
        if (fs::is_symlink(top, error))
            args.insert(args.end(), {"--symlink", fs::read_symlink(top, error).string(), top});
        else if (fs::is_directory(top, error))
            args.insert(args.end(), {"--ro-bind", top, top});
    }
    // /tmp and /dev/shm as everywhere (sticky, anyone's): bubblewrap may make them as root for
    // another user.
    args.insert(args.end(), {"--proc", "/proc", "--dev", "/dev", "--perms", "1777", "--tmpfs", "/dev/shm",
                             "--perms", "1777", "--tmpfs", "/tmp"});
    return args;
}

// How bubblewrap starts. As the grader's user when it is not root, or as the child's: in a user
// namespace of its own, and it binds what that user may reach. As root, with `setpriv`: without a
// user namespace, binding with root's rights whatever folder the project lies in, and setpriv
// becomes the child's user just before the program, with no capabilities left to gain back.
struct bubblewrap {
    fs::path program;
    fs::path setpriv; // empty: bubblewrap starts as the child's user (or the grader's)
};

std::vector<std::string> bubblewrap_command(const bubblewrap& b, int user_id, const fs::path& work_dir,
                                            const std::vector<fs::path>& read_only) {
    // No network, its own process tree (a fork loop dies with it), IPC and host name;
    // --die-with-parent: killing bubblewrap (a timeout) kills everything inside.
    std::vector<std::string> args{b.program.string()};
    if (b.setpriv.empty())
        args.push_back("--unshare-all");
    else
        args.insert(args.end(), {"--unshare-pid", "--unshare-net", "--unshare-ipc", "--unshare-uts",
                                 "--unshare-cgroup-try"});
    args.push_back("--die-with-parent");
    const std::vector<std::string> system = system_view();
    args.insert(args.end(), system.begin(), system.end());
    // The folders above each bound path, made first (mode 0755): bubblewrap 0.8 makes those it
    // needs 0700, its own user's, which a child of another user could not pass through.
    std::vector<std::string> made;
    auto bind = [&](const char* how, const fs::path& p) {
        const fs::path path = fs::absolute(p).lexically_normal();
        fs::path above;
        for (const fs::path& part : path.parent_path()) {
            above /= part;
            if (above != above.root_path() &&
                std::find(made.begin(), made.end(), above.string()) == made.end()) {
                made.push_back(above.string());
                args.insert(args.end(), {"--dir", above.string()});
            }
        }
        args.insert(args.end(), {how, path.string(), path.string()});
        return path.string();
    };
    for (const fs::path& p : read_only) bind("--ro-bind", p);
    const std::string work = bind("--bind", work_dir);
    args.insert(args.end(), {"--chdir", work, "--"});
    if (!b.setpriv.empty()) {
        const std::string id = std::to_string(user_id);
        args.insert(args.end(), {b.setpriv.string(), "--reuid=" + id, "--regid=" + id, "--clear-groups",
                                 "--inh-caps=-all", "--bounding-set=-all", "--no-new-privs", "--"});
    }
    return args;
}

// A uid of the children's range held by one child alone, across processes: two graders on one
// machine (a class graded in parallel, ctest -j) never give two children the same user, whose
// limit on processes one child's fork loop would use up for the other. A lock file per uid, in a
// folder of the grader's own user; the lock goes with the file descriptor.
struct user_lease {
    int fd = -1;
    ~user_lease() { close(fd); }
};

std::shared_ptr<const void> lease_user(unsigned first, int& uid) {
    static std::atomic<unsigned> next{static_cast<unsigned>(getpid())};
    // Machine-wide, so not under TMPDIR: two graders with different TMPDIRs must see one another's.
    const fs::path dir = fs::path("/tmp") / ("skinning-grader-users-" + std::to_string(geteuid()));
    fs::create_directories(dir);
    // Made by another user (or a link) before us, it could hand our lock files to them.
    struct stat status {};
    if (lstat(dir.c_str(), &status) != 0 || !S_ISDIR(status.st_mode) || status.st_uid != geteuid())
        throw std::runtime_error(tr("{0}: not a folder of the grader's own user", {dir.string()}));
    fs::permissions(dir, fs::perms::owner_all);
    for (int round = 0; round < 2; ++round)
        for (unsigned tries = 0; tries < user_ids; ++tries) {
            const unsigned candidate = first + next++ % user_ids;
            auto lease = std::make_shared<user_lease>();
            lease->fd = open((dir / std::to_string(candidate)).c_str(),
                             O_CREAT | O_RDWR | O_CLOEXEC | O_NOFOLLOW, 0600);
            if (lease->fd < 0) throw std::runtime_error(tr("{0}: cannot make a lock file", {dir.string()}));
            // The first round takes a free one; when all are busy, the second waits for one.
            if (flock(lease->fd, round == 0 ? LOCK_EX | LOCK_NB : LOCK_EX) == 0) {
                uid = static_cast<int>(candidate);
                return lease;
            }
        }
    throw std::runtime_error(tr("no user for a child process is free"));
}

struct machine {
    bubblewrap way;         // way.program empty: bubblewrap is not used
    std::string problem;    // why bubblewrap is not used, when it is not (in the report language)
    bool installed = false; // bwrap is on the PATH
};

// Starts /bin/true in bubblewrap started `way`, as the children will be (as another user when we
// are root): empty when it ran, else what went wrong, in a line.
std::string try_bubblewrap(const bubblewrap& way, unsigned first_user_id) {
    // In an empty folder of its own: a child's user is given the folder it runs in, and the system's
    // temporary folder must stay the system's.
    std::string pattern = (fs::temp_directory_path() / "skinning-grader-probe-XXXXXX").string();
    if (!mkdtemp(pattern.data())) return tr("cannot make a folder to try bubblewrap in");
    const fs::path here = pattern;
    confinement test;
    if (geteuid() == 0) test.lease = lease_user(first_user_id, test.user_id);
    test.wrapper_becomes_user = !way.setpriv.empty();
    std::vector<std::string> argv = bubblewrap_command(way, test.user_id, here, {});
    argv.push_back("/bin/true");
    process_limits limits;
    limits.wall_seconds = 10;
    const child_outcome outcome = run_child(argv, "", here, limits, {}, test);
    std::error_code ignored;
    fs::remove_all(here, ignored);
    if (outcome.started && outcome.exit_code == 0) return {};
    const std::string first_line = outcome.output.substr(0, outcome.output.find('\n'));
    return first_line.empty() ? tr("bubblewrap cannot start here")
                              : tr("bubblewrap cannot start here: {0}", {first_line});
}

// Tries bubblewrap once. As root, first as root with setpriv; then as the child's user, which is
// what a container that lets no one mount but in a user namespace of their own allows.
machine probe(unsigned first_user_id) {
    machine m;
    const fs::path bwrap = find_on_path("bwrap");
    if (bwrap.empty()) {
        m.problem = tr("bubblewrap is not installed");
        return m;
    }
    m.installed = true;
    std::vector<bubblewrap> ways;
    if (const fs::path setpriv = find_on_path("setpriv"); geteuid() == 0 && !setpriv.empty())
        ways.push_back({bwrap, setpriv});
    ways.push_back({bwrap, {}});
    for (const bubblewrap& way : ways) {
        const std::string problem = try_bubblewrap(way, first_user_id);
        if (problem.empty()) {
            m.way = way;
            m.problem.clear();
            return m;
        }
        if (m.problem.empty()) m.problem = problem; // the first way's: the one meant to work
    }
    return m;
}

// The first folder on the way to `path` (absolute, normal) that the user `uid`, whose group has
// the same number and who is in no other, may not pass through, or `path` itself when that user
// may not read it (a file) or pass through it (a folder); empty when there is none, or when a part
// is not there (yet).
fs::path first_closed(const fs::path& path, unsigned uid) {
    constexpr unsigned read = 4, search = 1;
    fs::path at;
    for (const fs::path& part : path) {
        at /= part;
        struct stat status {};
        if (stat(at.c_str(), &status) != 0) return {};
        unsigned wanted = search;
        if (at == path && !S_ISDIR(status.st_mode))
            wanted = (status.st_mode & S_IXUSR) ? read | search : read; // a program is run too
        const unsigned shift = status.st_uid == uid ? 6 : status.st_gid == uid ? 3 : 0;
        if (((status.st_mode >> shift) & wanted) != wanted) return at;
    }
    return {};
}

} // namespace

sandbox::sandbox(const sandbox_settings& settings)
    : own_users_(geteuid() == 0), first_user_id_(settings.first_user_id) {
    if (!settings.bubblewrap) {
        turned_off_ = true;
        bubblewrap_problem_ = tr("turned off in the config");
        return;
    }
    static const machine found = [&] {
        machine m = probe(settings.first_user_id);
        if (!m.problem.empty() && m.installed)
            std::fprintf(stderr, "grade: %s\n",
                         tr("{0}; student code runs with the limits alone", {m.problem}).c_str());
        return m;
    }();
    bubblewrap_ = !found.way.program.empty();
    bubblewrap_problem_ = found.problem;
    bwrap_ = found.way.program;
    setpriv_ = found.way.setpriv;
}

confinement sandbox::confine(const fs::path& work_dir, const std::vector<fs::path>& read_only) const {
    confinement c;
    if (own_users_) c.lease = lease_user(first_user_id_, c.user_id);
    if (bubblewrap_) {
        c.wrapper = bubblewrap_command({bwrap_, setpriv_}, c.user_id, work_dir, read_only);
        c.wrapper_becomes_user = !setpriv_.empty();
    }
    return c;
}

std::string sandbox::unreachable(const std::vector<fs::path>& paths) const {
    if (!own_users_ || !setpriv_.empty()) return {};
    for (const fs::path& given : paths) {
        const fs::path path = fs::absolute(given).lexically_normal();
        std::error_code error;
        fs::path closed = first_closed(path, first_user_id_);
        if (const fs::path real = fs::weakly_canonical(path, error); closed.empty() && !error && real != path)
            closed = first_closed(real, first_user_id_); // the folders a symbolic link leads through
        if (closed.empty()) continue;
        struct stat status {};
        stat(closed.c_str(), &status);
        char mode[8];
        std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(status.st_mode & 07777));
        const std::string instead =
            bubblewrap_ ? tr("; or let bubblewrap start as root, which needs setpriv, of util-linux, and a "
                             "machine that lets root mount: it hands the children what they need itself")
            : turned_off_
                ? tr("; or turn bubblewrap on in the config: started as root, it hands the children "
                     "what they need itself")
                : tr("; or make bubblewrap work here ({0}; as root it needs setpriv, of util-linux): "
                     "started as root, it hands the children what they need itself",
                     {bubblewrap_problem_});
        return tr("student code runs as uid {0}, which cannot reach {1}: {2} (owner uid {3}, mode {4}) is "
                  "closed to other users. Open it to them (chmod {5} {2}) or move the project, its build and "
                  "the model where they may enter{6}",
                  {std::to_string(first_user_id_), path.string(), closed.string(),
                   std::to_string(status.st_uid), mode, S_ISDIR(status.st_mode) ? "o+x" : "o+r", instead});
    }
    return {};
}

std::vector<std::string> sandbox::protections() const {
    std::vector<std::string> lines{
        tr("its own session and process group, killed as a whole at the wall-clock limit"),
        tr("limits on CPU time, memory, processes and file size; its output captured and capped")};
    lines.push_back(own_users_
                        ? tr("an unprivileged user of its own (uid {0} to {1})",
                             {std::to_string(first_user_id_), std::to_string(first_user_id_ + user_ids - 1)})
                        : tr("the grader's own user (the grader does not run as root)"));
    lines.push_back(bubblewrap_
                        ? tr("bubblewrap: no network, its own process tree, the system and the files it "
                             "needs read-only, nothing else but its own working folder")
                        : tr("no bubblewrap ({0})", {bubblewrap_problem_}));
    return lines;
}

} // namespace grader
