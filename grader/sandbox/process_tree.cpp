#include "sandbox/process_tree.hpp"

#include <cstdio>
#include <cstdlib>
#include <dirent.h>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

namespace grader {
namespace {

struct process_stat {
    pid_t parent = 0;
    double cpu_seconds = 0.0;
};

std::string read_small_file(const std::string& path) {
    std::string text;
    if (std::FILE* f = std::fopen(path.c_str(), "re")) {
        char buffer[1024];
        const std::size_t n = std::fread(buffer, 1, sizeof buffer, f);
        text.assign(buffer, n);
        std::fclose(f);
    }
    return text;
}

// /proc/PID/stat: the fields after the command name in parentheses (which may hold spaces and
// parentheses itself, so the last ')' ends it): state ppid ... utime(14) stime cutime cstime.
bool read_stat(pid_t pid, process_stat& out) {
    const std::string text = read_small_file("/proc/" + std::to_string(pid) + "/stat");
    const auto close = text.rfind(')');
    if (close == std::string::npos) return false;
    std::vector<long long> fields;
    const char* p = text.c_str() + close + 2;
    fields.push_back(0); // the state, a letter
    while (*p && *p != ' ') ++p;
    while (*p == ' ' && fields.size() < 16) {
        char* end = nullptr;
        fields.push_back(std::strtoll(p + 1, &end, 10));
        p = end;
    }
    if (fields.size() < 16) return false;
    static const double ticks = static_cast<double>(sysconf(_SC_CLK_TCK));
    out.parent = static_cast<pid_t>(fields[1]);
    out.cpu_seconds = static_cast<double>(fields[11] + fields[12] + fields[13] + fields[14]) / ticks;
    return true;
}

// /proc/PID/task/TID/schedstat: time on a processor, time waiting on a run queue (ns), slices.
double waiting_seconds(pid_t pid) {
    double total = 0.0;
    const std::string tasks = "/proc/" + std::to_string(pid) + "/task";
    DIR* dir = opendir(tasks.c_str());
    if (!dir) return 0.0;
    while (const dirent* entry = readdir(dir)) {
        if (entry->d_name[0] < '0' || entry->d_name[0] > '9') continue;
        const std::string text = read_small_file(tasks + "/" + entry->d_name + "/schedstat");
        unsigned long long on_cpu = 0, waiting = 0;
        if (std::sscanf(text.c_str(), "%llu %llu", &on_cpu, &waiting) == 2)
            total += static_cast<double>(waiting) * 1e-9;
    }
    closedir(dir);
    return total;
}

} // namespace

tree_times measure_tree(pid_t root, bool with_waiting) {
    std::map<pid_t, process_stat> all;
    if (DIR* proc = opendir("/proc")) {
        while (const dirent* entry = readdir(proc)) {
            char* end = nullptr;
            const long pid = std::strtol(entry->d_name, &end, 10);
            if (pid <= 0 || *end != '\0') continue;
            process_stat s;
            if (read_stat(static_cast<pid_t>(pid), s)) all[static_cast<pid_t>(pid)] = s;
        }
        closedir(proc);
    }
    std::multimap<pid_t, pid_t> children;
    for (const auto& [pid, s] : all) children.emplace(s.parent, pid);
    std::vector<pid_t> members;
    if (all.count(root)) members.push_back(root);
    for (std::size_t k = 0; k < members.size() && members.size() < all.size(); ++k) {
        const auto [first, last] = children.equal_range(members[k]);
        for (auto c = first; c != last; ++c) members.push_back(c->second);
    }
    tree_times times;
    for (pid_t pid : members) {
        times.cpu_seconds += all[pid].cpu_seconds;
        if (with_waiting) times.waiting_seconds += waiting_seconds(pid);
    }
    times.processes = static_cast<int>(members.size());
    return times;
}

} // namespace grader
