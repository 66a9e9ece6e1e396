// libFuzzer target: grader::unpack_archive (a student's .zip or .tar.gz, intake/archive.hpp) and
// grader::unpack_download (a class's download, refusing entries one student at a time) on the same
// arbitrary bytes. Whatever they are given, they must return (a refusal is `ok` false with a
// problem), and afterwards the folder they unpacked into may hold only folders and regular files,
// none of them a link, with no more than the limits allow, each named in UTF-8 (intake/entry_name.hpp);
// nothing may appear beside that folder.

#include "fuzz_check.hpp"
#include "intake/archive.hpp"
#include "base/utf8.hpp"

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

// One folder per fuzzing process, in the working folder (run_fuzzer.sh runs in its WORK, which it
// makes afresh; libFuzzer may end without running atexit): the archive's file, and `into` beside it.
const fs::path& work() {
    static const fs::path dir = [] {
        fs::path d = fs::absolute("archive-scratch-" + std::to_string(::getpid()));
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const fs::path archive = work() / "input.zip", into = work() / "into";
    {
        std::ofstream out(archive, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
    grader::unpack_limits limits;
    limits.total_bytes = 1u << 20; // small, so that an input that inflates reaches the limit soon
    limits.files = 50;
    for (const bool download : {false, true}) {
        fs::remove_all(into);
        fs::create_directory(into);
        const grader::unpack_result r = download ? grader::unpack_download(archive, into, limits, limits)
                                                 : grader::unpack_archive(archive, into, limits);
        FUZZ_CHECK(r.ok == r.problem.empty());
        FUZZ_CHECK(download || r.refused.empty());
        for (const grader::entry_problem& p : r.refused) FUZZ_CHECK(!p.problem.empty());
        std::uintmax_t bytes = 0;
        std::size_t files = 0;
        for (const auto& e : fs::recursive_directory_iterator(into)) {
            FUZZ_CHECK(!e.is_symlink());
            FUZZ_CHECK(e.is_directory() || e.is_regular_file());
            const std::string name = e.path().filename().string();
            FUZZ_CHECK(grader::valid_utf8(name) == name);
            if (e.is_regular_file()) bytes += e.file_size(), ++files;
        }
        // A refusal may leave the file it was writing, cut at the limit, and one file past the count.
        FUZZ_CHECK(bytes <= limits.total_bytes + (64u << 10));
        FUZZ_CHECK(files <= limits.files + 1);
        std::size_t beside = 0;
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(work())) ++beside;
        FUZZ_CHECK(beside == 2); // the input and `into`: nothing written outside
    }
    return 0;
}
