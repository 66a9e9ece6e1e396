// A class as course platforms export it: whose each file is (Moodle's and Canvas's names), archives
// unpacked safely (every kind of hostile entry refused or skipped, nothing written outside), names
// in UTF-8 whatever the archive's encoding and the process's locale, a damaged entry of a class's
// download costing only its student, and one student's files gathered where the grader finds them.

#include "intake/archive.hpp"
#include "intake/class_layout.hpp"
#include "intake/entry_name.hpp"
#include "intake/gather.hpp"
#include "submission/submission.hpp"
#include "support/archive_writer.hpp"
#include "support/files.hpp"
#include "support/zip_bytes.hpp"

#include <gtest/gtest.h>

#include <clocale>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using grader::unpack_archive;
using test_support::archive_item;
using test_support::archive_kind;
using test_support::read_file;
using test_support::temp_folder;
using test_support::write_archive;

// Every file and folder under `root`, relative, sorted: to see that nothing else was written.
std::vector<std::string> tree(const fs::path& root) {
    std::vector<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(root))
        names.push_back(fs::relative(e.path(), root).generic_string() + (e.is_symlink() ? "@" : ""));
    std::sort(names.begin(), names.end());
    return names;
}

TEST(PlatformNames, MoodleFoldersAndFlatFiles) {
    const auto folder4 = grader::moodle_name("Jane Doe_12345_assignsubmission_file", true);
    ASSERT_TRUE(folder4);
    EXPECT_EQ(folder4->name, "Jane Doe");
    EXPECT_EQ(folder4->id, "12345");
    EXPECT_EQ(folder4->file, "");
    const auto folder3 = grader::moodle_name("Jane Doe_12345_assignsubmission_file_", true); // Moodle 3
    ASSERT_TRUE(folder3);
    EXPECT_EQ(folder3->id, "12345");
    const auto flat = grader::moodle_name("Иван Петров_77_assignsubmission_file_stages.cpp", false);
    ASSERT_TRUE(flat);
    EXPECT_EQ(flat->name, "Иван Петров");
    EXPECT_EQ(flat->file, "stages.cpp");
    const auto flat_under = grader::moodle_name("Jane Doe_5_assignsubmission_file_my_stages.cpp", false);
    ASSERT_TRUE(flat_under);
    EXPECT_EQ(flat_under->file, "my_stages.cpp");
    const auto blind = grader::moodle_name("Participant_4242_assignsubmission_onlinetext", true);
    ASSERT_TRUE(blind);
    EXPECT_EQ(blind->name, "Participant");
    EXPECT_EQ(blind->id, "4242");
    EXPECT_FALSE(grader::moodle_name("Jane Doe_12345_assignsubmission_file", false)); // a file needs a name
    EXPECT_FALSE(grader::moodle_name("alice", true));
    EXPECT_FALSE(grader::moodle_name("Jane Doe_x1_assignsubmission_file", true));
}

TEST(PlatformNames, CanvasFilesLateAndAnonymous) {
    const auto plain = grader::canvas_name("doejane_12345_67890_stages.cpp");
    ASSERT_TRUE(plain);
    EXPECT_EQ(plain->name, "doejane");
    EXPECT_EQ(plain->id, "12345");
    EXPECT_EQ(plain->file, "stages.cpp");
    EXPECT_FALSE(plain->late);
    for (const char* late :
         {"doejane_LATE_12345_67890_skinning.vert", "doejane_late_12345_67890_skinning.vert"}) {
        const auto n = grader::canvas_name(late);
        ASSERT_TRUE(n) << late;
        EXPECT_TRUE(n->late) << late;
        EXPECT_EQ(n->name, "doejane");
        EXPECT_EQ(n->id, "12345");
        EXPECT_EQ(n->file, "skinning.vert");
    }
    const auto anonymous = grader::canvas_name("anon_x1y2_67890_stages.cpp");
    ASSERT_TRUE(anonymous);
    EXPECT_EQ(anonymous->name, "");
    EXPECT_EQ(anonymous->id, "anon_x1y2");
    const auto anonymous_late = grader::canvas_name("LATE_anon_x1y2_67890_stages.cpp");
    ASSERT_TRUE(anonymous_late);
    EXPECT_TRUE(anonymous_late->late);
    EXPECT_EQ(anonymous_late->id, "anon_x1y2");
    EXPECT_EQ(anonymous_late->name, "");
    EXPECT_FALSE(grader::canvas_name("stages.cpp"));
    EXPECT_FALSE(grader::canvas_name("doejane_12345_stages.cpp")); // no file id
    EXPECT_EQ(grader::canvas_original_name("stages-1.cpp"), "stages.cpp");
    EXPECT_EQ(grader::canvas_original_name("skinning-12.vert"), "skinning.vert");
    EXPECT_EQ(grader::canvas_original_name("stages.cpp"), "stages.cpp");
    EXPECT_EQ(grader::canvas_original_name("my-stages.cpp"), "my-stages.cpp");
}

TEST(SafeUnpacking, ZipAndTarGzUnpackWithTheirFolders) {
    for (const archive_kind kind : {archive_kind::zip, archive_kind::tar_gz}) {
        temp_folder dir;
        const fs::path file = dir.path / (kind == archive_kind::zip ? "a.zip" : "a.tar.gz");
        write_archive(file, kind,
                      {{"project/", "", archive_item::folder},
                       {"project/student/stages.cpp", "// stages\n"},
                       {"project\\shaders\\skinning.vert", "// shader\n"}, // as Windows tools write it
                       {"./top.txt", "top"}});
        fs::create_directory(dir.path / "out");
        const grader::unpack_result r = unpack_archive(file, dir.path / "out");
        ASSERT_TRUE(r.ok) << r.problem;
        EXPECT_EQ(r.files, 3u);
        EXPECT_EQ(read_file(dir.path / "out/project/student/stages.cpp"), "// stages\n");
        EXPECT_EQ(read_file(dir.path / "out/project/shaders/skinning.vert"), "// shader\n");
        EXPECT_EQ(tree(dir.path / "out"),
                  (std::vector<std::string>{"project", "project/shaders", "project/shaders/skinning.vert",
                                            "project/student", "project/student/stages.cpp", "top.txt"}));
    }
}

// Each hostile entry: the archive is refused with the entry named, and nothing is written outside
// the folder it was unpacked into.
TEST(SafeUnpacking, EntriesOutsideTheFolderAreRefused) {
    const std::vector<std::pair<std::string, std::string>> hostile{
        {"../escape.cpp", "goes up out of the archive's folder"},
        {"a/../../escape.cpp", "goes up out of the archive's folder"},
        {"..\\escape.cpp", "goes up out of the archive's folder"},
        {"/tmp/escape.cpp", "an absolute path"},
        {"C:\\escape.cpp", "an absolute path"},
    };
    for (const archive_kind kind : {archive_kind::zip, archive_kind::tar_gz})
        for (const auto& [name, why] : hostile) {
            temp_folder dir;
            const fs::path file = dir.path / (kind == archive_kind::zip ? "evil.zip" : "evil.tar.gz");
            write_archive(file, kind, {{"fine.cpp", "ok"}, {name, "owned"}});
            fs::create_directories(dir.path / "a/b/out");
            const grader::unpack_result r = unpack_archive(file, dir.path / "a/b/out");
            EXPECT_FALSE(r.ok) << name;
            EXPECT_NE(r.problem.find(why), std::string::npos) << r.problem;
            std::string shown = name; // libarchive itself may give `\` as `/`
            std::replace(shown.begin(), shown.end(), '\\', '/');
            EXPECT_TRUE(r.problem.find(name) != std::string::npos ||
                        r.problem.find(shown) != std::string::npos)
                << r.problem;
            EXPECT_EQ(tree(dir.path), (std::vector<std::string>{"a", "a/b", "a/b/out", "a/b/out/fine.cpp",
                                                                file.filename().string()}))
                << name;
        }
}

TEST(SafeUnpacking, LinksAndTheirTargetsAreNeverMade) {
    temp_folder dir;
    const fs::path file = dir.path / "links.tar.gz";
    write_archive(file, archive_kind::tar_gz,
                  {{"real.cpp", "real"},
                   {"up", "", archive_item::symlink, ".."},
                   {"up/escape.cpp", "through the link"}, // a real folder "up" is made instead
                   {"passwd", "", archive_item::symlink, "/etc/passwd"},
                   {"same.cpp", "", archive_item::hardlink, "real.cpp"}});
    fs::create_directory(dir.path / "out");
    const grader::unpack_result r = unpack_archive(file, dir.path / "out");
    ASSERT_TRUE(r.ok) << r.problem;
    EXPECT_EQ(tree(dir.path / "out"), (std::vector<std::string>{"real.cpp", "up", "up/escape.cpp"}));
    EXPECT_EQ(r.skipped, (std::vector<std::string>{"up: a symbolic link", "passwd: a symbolic link",
                                                   "same.cpp: a hard link"}));
    EXPECT_FALSE(fs::exists(dir.path / "escape.cpp"));
}

TEST(SafeUnpacking, LimitsStopAZipBombAndTooManyFiles) {
    temp_folder dir;
    const fs::path bomb = dir.path / "bomb.zip";
    write_archive(bomb, archive_kind::zip, {{"zeros.bin", std::string(8u << 20, '\0')}});
    EXPECT_LT(fs::file_size(bomb), 100'000u) << "the bomb is not compressed: the test means nothing";
    fs::create_directory(dir.path / "out");
    grader::unpack_limits small;
    small.total_bytes = 1u << 20;
    const grader::unpack_result big = unpack_archive(bomb, dir.path / "out", small);
    EXPECT_FALSE(big.ok);
    EXPECT_EQ(big.problem, "unpacks to more than 1 MiB");
    EXPECT_LE(fs::file_size(dir.path / "out/zeros.bin"), (1u << 20) + (64u << 10))
        << "written past the limit";

    const fs::path many = dir.path / "many.tar.gz";
    std::vector<archive_item> items;
    for (int k = 0; k < 12; ++k) items.push_back({"f" + std::to_string(k), "x"});
    write_archive(many, archive_kind::tar_gz, items);
    fs::create_directory(dir.path / "out2");
    grader::unpack_limits few;
    few.files = 10;
    const grader::unpack_result r = unpack_archive(many, dir.path / "out2", few);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.problem, "holds more than 10 files");

    const fs::path deep = dir.path / "deep.zip";
    std::string name;
    for (int k = 0; k < 20; ++k) name += "d/";
    write_archive(deep, archive_kind::zip, {{name + "f", "x"}});
    fs::create_directory(dir.path / "out3");
    const grader::unpack_result d = unpack_archive(deep, dir.path / "out3");
    EXPECT_FALSE(d.ok);
    EXPECT_NE(d.problem.find("nested more than 16 folders deep"), std::string::npos) << d.problem;
}

TEST(SafeUnpacking, TwoEntriesOfOneNameAndDamagedArchivesAreRefused) {
    temp_folder dir;
    const fs::path twice = dir.path / "twice.zip";
    write_archive(twice, archive_kind::zip, {{"stages.cpp", "first"}, {"stages.cpp", "second"}});
    fs::create_directory(dir.path / "out");
    const grader::unpack_result r = unpack_archive(twice, dir.path / "out");
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.problem, "stages.cpp: two entries of this name");
    EXPECT_EQ(read_file(dir.path / "out/stages.cpp"), "first") << "the second entry wrote over the first";

    const fs::path file_then_folder = dir.path / "clash.tar.gz";
    write_archive(file_then_folder, archive_kind::tar_gz, {{"a", "a file"}, {"a/b.cpp", "under it"}});
    fs::create_directory(dir.path / "out2");
    const grader::unpack_result clash = unpack_archive(file_then_folder, dir.path / "out2");
    EXPECT_FALSE(clash.ok);
    EXPECT_NE(clash.problem.find("a/b.cpp"), std::string::npos) << clash.problem;

    // Cut short, and not an archive at all.
    const fs::path good = dir.path / "good.zip";
    write_archive(good, archive_kind::zip, {{"stages.cpp", std::string(5000, 'x')}});
    const std::string bytes = read_file(good);
    std::ofstream(dir.path / "cut.zip", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    std::ofstream(dir.path / "text.zip") << "not an archive\n";
    for (const char* name : {"cut.zip", "text.zip"}) {
        const fs::path into = dir.path / (std::string("out-") + name);
        fs::create_directory(into);
        const grader::unpack_result broken = unpack_archive(dir.path / name, into);
        EXPECT_FALSE(broken.ok) << name;
        EXPECT_FALSE(broken.problem.empty()) << name;
    }
}

TEST(EntryNames, Utf8StaysCp866IsDecodedTheRestEscaped) {
    for (const char* utf8 :
         {"Иванов Иван_12345_assignsubmission_file_", "José Núñez", "王小明", "Émilie 😀", "plain.cpp"})
        EXPECT_EQ(grader::entry_name(utf8), utf8);
    // Windows' own compressed folder on a Russian system: CP866, without the UTF-8 mark.
    EXPECT_EQ(grader::entry_name("\x8F\xA5\xE2\xE0\xAE\xA2 \x8F\xF1\xE2\xE0/stages.cpp"),
              "Петров Пётр/stages.cpp");
    EXPECT_EQ(grader::entry_name("\xF0\xA6\xA8\xAA \xFC"
                                 "3"),
              "Ёжик №3");
    // CP1251's capitals fall on CP866's box drawing, which no name holds: kept escaped.
    EXPECT_EQ(grader::entry_name("\xC8\xE2\xE0\xED\xEE\xE2.cpp"), "%C8%E2%E0%ED%EE%E2.cpp");
    // What would end a CSV row or a line, recolour a terminal, or turn the text around.
    EXPECT_EQ(grader::entry_name("a\nb\tc\x1b[31m.cpp"), "a%0Ab%09c%1B[31m.cpp");
    EXPECT_EQ(grader::entry_name("evil\u202Eppc.exe"), "evil%E2%80%AEppc.exe");
    EXPECT_EQ(grader::entry_name("\x8F\xA5\n"), "Пе%0A");
}

// Moodle's and Canvas's downloads mark their names as UTF-8; Windows' compressed folder writes CP866
// without the mark, Info-ZIP on Linux UTF-8 without it; a tar's pax records hold UTF-8 (or the
// bytes, marked BINARY), an old tar the bytes. Each comes out as the one UTF-8 name, in the C
// locale (where libarchive lost every marked name that was not ASCII) as in C.UTF-8; a name marked
// as UTF-8 that is not is left out and said so.
TEST(SafeUnpacking, NamesComeOutInUtf8WhateverTheLocale) {
    temp_folder dir;
    const fs::path zip = dir.path / "names.zip";
    test_support::write_zip(
        zip, {{"Иванов Иван_12345_assignsubmission_file_/stages.cpp", "ru"},
              {"José Núñez_2_assignsubmission_file/skinning.vert", "fr"},
              {"王小明_3_assignsubmission_file/stages.cpp", "zh"},
              {"Émilie 😀_4_assignsubmission_file/stages.cpp", "emoji"},
              {"\x8F\xA5\xE2\xE0\xAE\xA2 \x8F\xF1\xE2\xE0\\\xE0\xA0\xA1\xAE\xE2\xA0.cpp", "cp866", false},
              {"Сидорова Анна/stages.cpp", "unmarked UTF-8", false},
              {"bad\xFF\xFE.cpp", "marked, not UTF-8"}});
    std::vector<fs::path> tars;
    for (const char* locale : {"C", "C.UTF-8"}) // libarchive's writer too writes otherwise in each
        for (const archive_kind kind : {archive_kind::tar_gz, archive_kind::ustar_gz}) {
            ASSERT_NE(std::setlocale(LC_ALL, locale), nullptr) << locale;
            tars.push_back(dir.path / (std::string(kind == archive_kind::tar_gz ? "pax-" : "ustar-") +
                                       locale + ".tar.gz"));
            write_archive(tars.back(), kind,
                          {{"Иванов Иван/stages.cpp", "ru"},
                           {"王小明/😀.vert", "zh"},
                           {"\x8F\xA5\xE2\xE0\xAE\xA2/stages.cpp", "cp866"}});
        }
    for (const char* locale : {"C", "C.UTF-8"}) {
        ASSERT_NE(std::setlocale(LC_ALL, locale), nullptr) << locale;
        const fs::path out = dir.path / (std::string("zip-") + locale);
        fs::create_directory(out);
        const grader::unpack_result r = unpack_archive(zip, out);
        ASSERT_TRUE(r.ok) << locale << ": " << r.problem;
        EXPECT_EQ(r.files, 6u) << locale;
        EXPECT_EQ(read_file(out / "Иванов Иван_12345_assignsubmission_file_/stages.cpp"), "ru") << locale;
        EXPECT_EQ(read_file(out / "José Núñez_2_assignsubmission_file/skinning.vert"), "fr") << locale;
        EXPECT_EQ(read_file(out / "王小明_3_assignsubmission_file/stages.cpp"), "zh") << locale;
        EXPECT_EQ(read_file(out / "Émilie 😀_4_assignsubmission_file/stages.cpp"), "emoji") << locale;
        EXPECT_EQ(read_file(out / "Петров Пётр/работа.cpp"), "cp866") << locale;
        EXPECT_EQ(read_file(out / "Сидорова Анна/stages.cpp"), "unmarked UTF-8") << locale;
        EXPECT_EQ(tree(out).size(), 12u) << locale << ": six folders and six files, nothing else";
        EXPECT_EQ(r.skipped,
                  (std::vector<std::string>{"entry 7: a name that cannot be read (not UTF-8, though "
                                            "the archive says it is)"}))
            << locale;
        for (const fs::path& tar : tars) {
            const fs::path into = dir.path / (tar.stem().stem().string() + "-read-in-" + locale);
            fs::create_directory(into);
            const grader::unpack_result t = unpack_archive(tar, into);
            ASSERT_TRUE(t.ok) << tar << " in " << locale << ": " << t.problem;
            EXPECT_EQ(read_file(into / "Иванов Иван/stages.cpp"), "ru") << tar << " in " << locale;
            EXPECT_EQ(read_file(into / "王小明/😀.vert"), "zh") << tar << " in " << locale;
            EXPECT_EQ(read_file(into / "Петров/stages.cpp"), "cp866") << tar << " in " << locale;
            EXPECT_EQ(tree(into).size(), 6u) << tar << " in " << locale;
        }
    }
    std::setlocale(LC_ALL, "C");
}

// A course platform's download of the whole class: an entry that would refuse a student's archive
// (damaged, hostile, twice) refuses only the student whose folder or file it lies in, and everyone
// else is unpacked; a download cut short keeps what came before the cut. Only one that is no
// archive at all is refused.
TEST(SafeUnpacking, ADamagedEntryOfADownloadCostsOnlyItsStudent) {
    temp_folder dir;
    const fs::path zip = dir.path / "download.zip";
    test_support::write_zip(zip, {{"Anna_1_assignsubmission_file/stages.cpp", "a"},
                                  {"Boris_2_assignsubmission_file/stages.cpp", "damaged", true, true},
                                  {"Boris_2_assignsubmission_file/skinning.vert", "after the damage"},
                                  {"Vera_3_assignsubmission_file_stages.cpp", "flat, damaged", true, true},
                                  {"Gleb_4_assignsubmission_file/../../escape.cpp", "hostile"},
                                  {"Dina_5_assignsubmission_file/stages.cpp", "first"},
                                  {"Dina_5_assignsubmission_file/stages.cpp", "second"},
                                  {"../nobody.cpp", "hostile, nobody's"},
                                  {"Anna_1_assignsubmission_file/skinning.vert", "a"}});
    const grader::unpack_limits whole{1u << 30, 1000, 16};
    const fs::path out = dir.path / "out";
    fs::create_directory(out);
    const grader::unpack_result r = grader::unpack_download(zip, out, whole, {});
    ASSERT_TRUE(r.ok) << r.problem;
    std::vector<std::string> refused;
    for (const auto& p : r.refused) refused.push_back(p.top + (p.top_folder ? "/" : "") + " " + p.problem);
    ASSERT_EQ(refused.size(), 5u);
    EXPECT_EQ(refused[0].rfind("Boris_2_assignsubmission_file/ Boris_2_assignsubmission_file/stages.cpp: "
                               "damaged or encrypted (ZIP bad CRC",
                               0),
              0u)
        << refused[0];
    EXPECT_EQ(
        refused[1].rfind("Vera_3_assignsubmission_file_stages.cpp Vera_3_assignsubmission_file_stages.cpp: "
                         "damaged or encrypted",
                         0),
        0u)
        << refused[1];
    EXPECT_EQ(refused[2],
              "Gleb_4_assignsubmission_file/ Gleb_4_assignsubmission_file/../../escape.cpp: goes up "
              "out of the archive's folder (..)");
    EXPECT_EQ(refused[3],
              "Dina_5_assignsubmission_file/ Dina_5_assignsubmission_file/stages.cpp: two entries "
              "of this name");
    EXPECT_EQ(refused[4], " ../nobody.cpp: goes up out of the archive's folder (..)");
    // The damaged file is removed, not left half written; Boris's later entry is not unpacked.
    EXPECT_EQ(tree(out), (std::vector<std::string>{
                             "Anna_1_assignsubmission_file", "Anna_1_assignsubmission_file/skinning.vert",
                             "Anna_1_assignsubmission_file/stages.cpp", "Boris_2_assignsubmission_file",
                             "Dina_5_assignsubmission_file", "Dina_5_assignsubmission_file/stages.cpp"}));
    EXPECT_FALSE(fs::exists(dir.path / "escape.cpp"));
    // A student's own archive is refused whole for the same entry.
    fs::create_directory(dir.path / "strict");
    const grader::unpack_result strict = unpack_archive(zip, dir.path / "strict");
    EXPECT_FALSE(strict.ok);
    EXPECT_NE(strict.problem.find("Boris_2_assignsubmission_file/stages.cpp: damaged"), std::string::npos)
        << strict.problem;

    // Each refused entry goes to its student, even one with nothing else in the download (Vera,
    // Gleb), and nobody else's; one of nobody's is listed as not graded.
    const grader::class_listing listing = grader::list_class(out, {}, r.refused);
    std::vector<std::string> rows;
    for (const auto& e : listing.entries)
        rows.push_back(e.key + " " + std::to_string(e.sources.size()) + " " +
                       std::to_string(e.problems.size()));
    EXPECT_EQ(rows, (std::vector<std::string>{"Anna_1 1 0", "Boris_2 1 1", "Dina_5 1 1", "Gleb_4 0 1",
                                              "Vera_3 0 1"}));
    EXPECT_EQ(listing.ignored,
              (std::vector<std::string>{"the class's download: ../nobody.cpp: goes up out of the archive's "
                                        "folder (..)"}));
    std::map<std::string, grader::gathered> got;
    for (const auto& e : listing.entries)
        got[e.key] = grader::gather_submission(e, dir.path / "reports" / e.key / "submission");
    EXPECT_EQ(got["Anna_1"].problem, "");
    EXPECT_EQ(read_file(got["Anna_1"].folder / "stages.cpp"), "a");
    EXPECT_EQ(got["Boris_2"].problem.rfind("the class's download: Boris_2_assignsubmission_file/stages.cpp: "
                                           "damaged or encrypted",
                                           0),
              0u)
        << got["Boris_2"].problem;
    EXPECT_EQ(got["Gleb_4"].problem,
              "the class's download: Gleb_4_assignsubmission_file/../../escape.cpp: goes "
              "up out of the archive's folder (..)");

    // Deflated data that does not inflate; and the same download cut short in its third entry.
    const fs::path deflated = dir.path / "deflated.zip";
    write_archive(deflated, archive_kind::zip,
                  {{"Anna_1_assignsubmission_file/stages.cpp", std::string(20000, 'a')},
                   {"Boris_2_assignsubmission_file/stages.cpp", std::string(20000, 'b')},
                   {"Vera_3_assignsubmission_file/stages.cpp", std::string(20000, 'v')}});
    const std::string bytes = read_file(deflated);
    const std::string boris = "Boris_2_assignsubmission_file/stages.cpp";
    const std::size_t name_at = bytes.find(boris); // the first is its local header's
    ASSERT_NE(name_at, std::string::npos);
    const std::size_t extra = static_cast<unsigned char>(bytes[name_at - 2]) |
                              static_cast<std::size_t>(static_cast<unsigned char>(bytes[name_at - 1])) << 8;
    std::string damaged = bytes;
    for (std::size_t k = 0; k < 6; ++k) damaged[name_at + boris.size() + extra + k] ^= 0x5A;
    std::ofstream(dir.path / "inflates-badly.zip", std::ios::binary) << damaged;
    std::ofstream(dir.path / "cut.zip", std::ios::binary) << bytes.substr(0, bytes.find("Vera_3") + 60);
    std::ofstream(dir.path / "text.zip") << "not an archive\n";
    for (const char* name : {"inflates-badly.zip", "cut.zip", "text.zip"}) {
        const fs::path into = dir.path / (std::string("out-") + name);
        fs::create_directory(into);
        const grader::unpack_result d = grader::unpack_download(dir.path / name, into, whole, {});
        if (name == std::string("text.zip")) {
            EXPECT_FALSE(d.ok);
            EXPECT_EQ(d.problem.rfind("not a .zip or .tar.gz the grader can read", 0), 0u) << d.problem;
            continue;
        }
        ASSERT_TRUE(d.ok) << name << ": " << d.problem;
        EXPECT_EQ(read_file(into / "Anna_1_assignsubmission_file/stages.cpp"), std::string(20000, 'a'))
            << name;
        std::vector<std::string> tops;
        for (const auto& p : d.refused) tops.push_back(p.top);
        if (name == std::string("cut.zip")) { // cut in Vera's data: hers is damaged, and what follows lost
            EXPECT_EQ(read_file(into / "Boris_2_assignsubmission_file/stages.cpp"), std::string(20000, 'b'));
            ASSERT_EQ(tops, (std::vector<std::string>{"Vera_3_assignsubmission_file", ""}));
            EXPECT_NE(
                d.refused[0].problem.find("Vera_3_assignsubmission_file/stages.cpp: damaged or encrypted"),
                std::string::npos)
                << d.refused[0].problem;
            EXPECT_EQ(
                d.refused[1].problem.rfind(
                    "the rest of the download, after Vera_3_assignsubmission_file/stages.cpp, cannot be read",
                    0),
                0u)
                << d.refused[1].problem;
        } else {
            EXPECT_EQ(read_file(into / "Vera_3_assignsubmission_file/stages.cpp"), std::string(20000, 'v'));
            ASSERT_EQ(tops, (std::vector<std::string>{"Boris_2_assignsubmission_file"}));
            EXPECT_NE(d.refused[0].problem.find(boris + ": damaged or encrypted"), std::string::npos)
                << d.refused[0].problem;
            EXPECT_FALSE(fs::exists(into / boris));
        }
    }
}

void write(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
}

TEST(ClassLayout, EveryPlatformsNamesGiveOneEntryPerStudent) {
    temp_folder dir;
    const fs::path c = dir.path / "class";
    write(c / "alice/stages.cpp", "a");
    write(c / "Jane Doe_101_assignsubmission_file/project/stages.cpp", "j");
    write(c / "Jane Doe_101_assignsubmission_onlinetext/onlinetext.html", "<p>see the zip</p>");
    write(c / "Ivan Petrov_102_assignsubmission_file_stages.cpp", "i");
    write(c / "Ivan Petrov_102_assignsubmission_file_skinning.vert", "i");
    write(c / "doejohn_LATE_2001_9001_stages-1.cpp", "d");
    write(c / "doejohn_LATE_2001_9002_skinning.vert", "d");
    write(c / "bob.tar.gz", "b");
    write(c / "notes.txt", "?");
    write(c / ".DS_Store", "?");
    write(c / "reports/alice/report.json", "{}"); // the --out folder, inside
    const grader::class_listing listing = grader::list_class(c, c / "reports");
    std::vector<std::string> keys;
    for (const auto& e : listing.entries)
        keys.push_back(e.key + " " + e.platform + " [" + e.name + "] [" + e.id + "]" +
                       (e.late ? " late" : "") + " " + std::to_string(e.sources.size()));
    EXPECT_EQ(keys, (std::vector<std::string>{"Ivan Petrov_102 moodle [Ivan Petrov] [102] 2",
                                              "Jane Doe_101 moodle [Jane Doe] [101] 2",
                                              "alice folder [alice] [] 1", "bob archive [bob] [] 1",
                                              "doejohn_2001 canvas [doejohn] [2001] late 2"}));
    EXPECT_EQ(listing.entries[4].sources[0].as, "stages.cpp")
        << "Canvas's rename of a second upload is undone";
    EXPECT_EQ(listing.entries[0].sources[0].as, "skinning.vert");
    ASSERT_EQ(listing.ignored.size(), 1u);
    EXPECT_EQ(listing.ignored[0].rfind("notes.txt", 0), 0u) << listing.ignored[0];

    temp_folder empty;
    EXPECT_THROW(grader::list_class(empty.path), grader::grader_error);
    EXPECT_THROW(grader::list_class(empty.path / "none"), grader::grader_error);
}

TEST(Gathering, FoldersStayArchivesAreUnpackedAndFlatFilesGetTheirNames) {
    temp_folder dir;
    const fs::path c = dir.path / "class";
    write(c / "alice/stages.cpp", "a");
    write(c / "alice/skinning.vert", "a");
    write_archive(c / "bob.zip", archive_kind::zip,
                  {{"bob/project/student/stages.cpp", "b"},
                   {"bob/project/shaders/skinning.vert", "b"},
                   {"__MACOSX/bob/project/student/._stages.cpp", "resource fork"}});
    fs::create_directories(c / "Jane Doe_101_assignsubmission_file");
    write_archive(c / "Jane Doe_101_assignsubmission_file/work.tar.gz", archive_kind::tar_gz,
                  {{"stages.cpp", "j"}, {"skinning.vert", "j"}, {"link", "", archive_item::symlink, "/etc"}});
    write(c / "doejohn_2001_9001_stages.cpp", "d1");
    write(c / "doejohn_2001_9003_stages-1.cpp", "d2");
    write(c / "doejohn_2001_9002_skinning.vert", "d");
    write_archive(c / "eve.zip", archive_kind::zip, {{"../stages.cpp", "e"}});
    const grader::class_listing listing = grader::list_class(c);
    std::map<std::string, grader::gathered> got;
    for (const auto& e : listing.entries)
        got[e.key] = grader::gather_submission(e, dir.path / "out" / e.key / "submission");

    EXPECT_EQ(got["alice"].folder, c / "alice") << "a plain folder is graded where it is";
    const grader::submission bob = grader::find_submission(got["bob"].folder);
    EXPECT_EQ(read_file(bob.stages_cpp), "b");
    EXPECT_EQ(bob.stages_cpp,
              fs::absolute(dir.path / "out/bob/submission/bob/bob/project/student/stages.cpp"));

    const grader::submission jane = grader::find_submission(got["Jane Doe_101"].folder);
    EXPECT_EQ(read_file(jane.vertex_shader), "j");
    ASSERT_EQ(got["Jane Doe_101"].notes.size(), 1u);
    EXPECT_EQ(got["Jane Doe_101"].notes[0], "work.tar.gz: link: a symbolic link, not unpacked");

    // Two files that are both stages.cpp: the grader names both rather than choose.
    try {
        grader::find_submission(got["doejohn_2001"].folder);
        ADD_FAILURE() << "two candidates for stages.cpp were not reported";
    } catch (const grader::grader_error& e) {
        EXPECT_NE(std::string(e.what()).find("2 files could be the stages.cpp"), std::string::npos)
            << e.what();
    }
    EXPECT_NE(got["eve"].problem.find("eve.zip: ../stages.cpp: goes up out"), std::string::npos)
        << got["eve"].problem;
    EXPECT_FALSE(fs::exists(dir.path / "out/eve/stages.cpp"));
    EXPECT_FALSE(fs::exists(dir.path / "out/eve/submission/eve")) << "a refused archive's files are removed";

    // Gathering again starts afresh: a file left from before is not graded.
    write(dir.path / "out/bob/submission/stages.cpp", "stale");
    const auto bob_entry = std::find_if(listing.entries.begin(), listing.entries.end(),
                                        [](const grader::class_entry& e) { return e.key == "bob"; });
    ASSERT_NE(bob_entry, listing.entries.end());
    const grader::gathered again = grader::gather_submission(*bob_entry, dir.path / "out/bob/submission");
    EXPECT_EQ(read_file(grader::find_submission(again.folder).stages_cpp), "b");
}

} // namespace
