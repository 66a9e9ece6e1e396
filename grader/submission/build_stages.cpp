#include "submission/build_stages.hpp"

#include "base/fingerprint.hpp"
#include "base/scratch_name.hpp"
#include "gl/shader.hpp"
#include "messages/translate.hpp"
#include "submission/submission.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace grader {
namespace fs = std::filesystem;

build_recipe load_recipe(const fs::path& file) {
    std::ifstream in(file);
    if (!in)
        throw grader_error(
            tr("{0}: not found (build the project first: cmake --build --preset default)", {file.string()}));
    build_recipe r;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (line.empty()) continue;
        const auto eq = line.find('=');
        if (eq == std::string::npos)
            throw grader_error(tr("{0}:{1}: no '='", {file.string(), std::to_string(number)}));
        const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
        if (key == "compiler")
            r.compiler = value;
        else if (key == "flag")
            r.flags.push_back(value);
        else if (key == "include")
            r.include_dirs.push_back(value);
        else if (key == "sanitized")
            r.sanitized = value == "1";
        else if (key == "runner")
            r.runner = value;
        else if (key == "reference_library_dir")
            r.reference_library_dir = value;
        else if (key == "no_stages_library_dir")
            r.no_stages_library_dir = value;
        else if (key == "golden")
            r.golden = value;
        else if (key == "source_dir")
            r.source_dir = value;
        else
            throw grader_error(
                tr("{0}:{1}: unknown key '{2}'", {file.string(), std::to_string(number), key}));
    }
    if (r.compiler.empty() || r.runner.empty())
        throw grader_error(tr("{0}: incomplete recipe", {file.string()}));
    return r;
}

namespace {

// Names the cache entry: the source and everything that changes what the compiler makes of it.
std::string cache_key(const std::string& source, const build_recipe& recipe) {
    fingerprint f;
    // The runner changes whenever the framework it was built from does: its headers too.
    f.add(source).add(recipe.compiler).add_file(recipe.runner);
    for (const auto& flag : recipe.flags) f.add(flag);
    for (const auto& dir : recipe.include_dirs) f.add(dir);
    return f.hex();
}

// The files a compilation read, from the compiler's make-style dependency file.
std::vector<fs::path> dependencies(const fs::path& depfile) {
    std::vector<fs::path> files;
    std::ifstream in(depfile);
    std::string word, token;
    bool target = true;
    for (char c; in.get(c);) {
        if (c == '\\' && in.peek() != EOF) {
            const char next = static_cast<char>(in.get());
            if (next == ' ')
                token += ' ';
            else if (next != '\n')
                token += c, token += next;
            continue;
        }
        if (!std::isspace(static_cast<unsigned char>(c))) {
            token += c;
            continue;
        }
        if (token.empty()) continue;
        if (target)
            target = token.back() != ':';
        else
            files.emplace_back(token);
        token.clear();
    }
    if (!token.empty() && !target) files.emplace_back(token);
    return files;
}

} // namespace

bool starts_with_stages_include(const std::string& source) {
    std::size_t at = 0;
    const auto skip = [&] {
        for (;;) {
            while (at < source.size() && std::isspace(static_cast<unsigned char>(source[at]))) ++at;
            if (source.compare(at, 2, "//") == 0) {
                at = source.find('\n', at);
                if (at == std::string::npos) at = source.size();
            } else if (source.compare(at, 2, "/*") == 0) {
                const std::size_t end = source.find("*/", at + 2);
                at = end == std::string::npos ? source.size() : end + 2;
            } else {
                return;
            }
        }
    };
    skip();
    if (at >= source.size() || source[at] != '#') return false;
    ++at;
    while (at < source.size() && (source[at] == ' ' || source[at] == '\t')) ++at;
    if (source.compare(at, 7, "include") != 0) return false;
    at += 7;
    while (at < source.size() && (source[at] == ' ' || source[at] == '\t')) ++at;
    return source.compare(at, 12, "\"stages.hpp\"") == 0;
}

namespace {

// stages.hpp precompiled with the recipe's compiler and flags, made once per recipe in the cache
// (about 3 s; it halves each submission's compile, most of which is reading GLM): the header to
// name with -include, with its .gch beside it. Empty when it cannot be made (then each compile
// reads the header itself, as without it). The compiler checks that a .gch fits its flags, and
// reads the header instead when it does not.
fs::path precompiled_stages_header(const build_recipe& recipe, const fs::path& cache_dir,
                                   const process_limits& limits) {
    fingerprint f;
    f.add("precompiled stages.hpp").add(recipe.compiler).add_file(recipe.runner);
    for (const auto& flag : recipe.flags) f.add(flag);
    for (const auto& dir : recipe.include_dirs) f.add(dir);
    const fs::path dir = cache_dir / ("pch-" + f.hex()), header = dir / "stages_pch.hpp";
    std::error_code error;
    if (fs::exists(dir / "stages_pch.hpp.gch", error)) return header;
    const fs::path scratch = cache_dir / scratch_name("pch");
    fs::remove_all(scratch, error);
    fs::create_directories(scratch, error);
    std::ofstream(scratch / "stages_pch.hpp") << "#include \"stages.hpp\"\n";
    std::vector<std::string> argv{recipe.compiler};
    for (const auto& flag : recipe.flags)
        if (flag != "-shared") argv.push_back(flag);
    for (const auto& d : recipe.include_dirs) argv.push_back("-I" + d);
    argv.insert(argv.end(), {"-x", "c++-header", "stages_pch.hpp", "-o", "stages_pch.hpp.gch"});
    // Our own header, not a student's: not confined, within the compile limits still.
    const child_outcome made = run_child(argv, "", scratch, limits, {}, {});
    if (made.started && made.exit_code == 0 && !made.timed_out)
        fs::rename(scratch, dir, error); // taken by another
    fs::remove_all(scratch, error);
    return fs::exists(dir / "stages_pch.hpp.gch", error) ? header : fs::path();
}

bool inside(const fs::path& file, const fs::path& folder) {
    const fs::path f = fs::weakly_canonical(file), d = fs::weakly_canonical(folder);
    const auto [end, ignored] = std::mismatch(d.begin(), d.end(), f.begin(), f.end());
    return end == d.end();
}

// A submission is its own two files: including the reference's source (or anything else of the
// project's but the framework's headers) is not allowed, whether or not the sandbox would hide it.
std::string foreign_include(const fs::path& scratch, const build_recipe& recipe,
                            const fs::path& precompiled) {
    for (const fs::path& file : dependencies(scratch / "stages.d")) {
        const fs::path full = file.is_absolute() ? file : scratch / file;
        bool allowed = inside(full, scratch) || inside(full, "/usr") ||
                       (!precompiled.empty() && inside(full, precompiled.parent_path()));
        for (const auto& dir : recipe.include_dirs) allowed = allowed || inside(full, dir);
        if (!allowed) return file.string();
    }
    return {};
}

} // namespace

stages_build build_stages(const fs::path& stages_cpp, const build_recipe& recipe, const fs::path& cache_dir,
                          const process_limits& limits, const sandbox& box) {
    stages_build result;
    const std::string source = fw::read_text_file(stages_cpp);
    result.library_dir = cache_dir / cache_key(source, recipe);
    const fs::path library = result.library_dir / "libstages.so";
    if (fs::exists(library)) {
        result.ok = result.cached = true;
        return result;
    }
    // Compiled in a folder of this grading's own, so that two gradings building the same source
    // at once (a class graded in parallel) never share a half-written file.
    const fs::path scratch = cache_dir / scratch_name("building");
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    // A copy named as the student knows it, so that messages say "stages.cpp:12:5".
    fs::copy_file(stages_cpp, scratch / stages_file, fs::copy_options::overwrite_existing);

    std::vector<std::string> argv{recipe.compiler};
    argv.insert(argv.end(), recipe.flags.begin(), recipe.flags.end());
    for (const auto& dir : recipe.include_dirs) argv.push_back("-I" + dir);
    std::vector<fs::path> visible(recipe.include_dirs.begin(), recipe.include_dirs.end());
    const fs::path precompiled = starts_with_stages_include(source)
                                     ? precompiled_stages_header(recipe, cache_dir, limits)
                                     : fs::path();
    if (!precompiled.empty()) {
        argv.insert(argv.end(), {"-include", precompiled.string()});
        visible.push_back(precompiled.parent_path());
    }
    argv.insert(argv.end(),
                {"-fdiagnostics-color=never", "-MD", "-MF", "stages.d", stages_file, "-o", "libstages.so"});
    const confinement jail = box.confine(scratch, visible);
    const child_outcome compiled = run_child(argv, "", scratch, limits, {}, jail);
    result.seconds = compiled.seconds;
    result.log = compiled.output;
    if (compiled.timed_out)
        result.log +=
            "\n" + tr("the compiler was stopped after {0} s", {std::to_string(limits.wall_seconds)});
    result.compiler_started = compiled.started;
    result.ok = compiled.started && compiled.exit_code == 0 && !compiled.timed_out;
    if (result.ok) {
        if (const std::string file = foreign_include(scratch, recipe, precompiled); !file.empty()) {
            result.ok = false;
            // Worded as a compiler's line ("stages.cpp: error: "), which the diagnosis picks out.
            result.log =
                "stages.cpp: error: " +
                tr("includes {0}, which is neither the framework's nor the system's: a submission is "
                   "its own two files",
                   {file}) +
                "\n" + result.log;
        }
    }
    if (result.ok) {
        // Ours, not the compiling user's: no later child may change a compiled submission.
        if (jail.user_id >= 0 && chown((scratch / "libstages.so").c_str(), geteuid(), getegid()) != 0)
            throw grader_error(tr("{0}: cannot take it over from the compiler's user",
                                  {(scratch / "libstages.so").string()}));
        // Renamed only when complete: a half-written library never counts as a cache hit.
        fs::create_directories(result.library_dir);
        fs::rename(scratch / "libstages.so", library);
    } else {
        result.library_dir = scratch; // kept for a look; the next build of this source starts afresh
        return result;
    }
    fs::remove_all(scratch);
    return result;
}

} // namespace grader
