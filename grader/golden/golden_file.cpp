#include "golden/golden_file.hpp"

#include "base/fingerprint.hpp"
#include "base/replace_file.hpp"
#include "messages/translate.hpp"
#include "model/byte_writer.hpp"
#include "runner/wire.hpp"
#include "submission/submission.hpp"

#include <fstream>
#include <iterator>

namespace grader {
namespace {

constexpr std::string_view magic = "SKGOLDEN";
constexpr std::size_t checksum_size = 16; // hex digits of a fingerprint

} // namespace

void write_golden(const std::filesystem::path& file, const golden_data& data) {
    fw::byte_writer out;
    out.bytes(std::string(magic));
    out.u32(golden_format_version);
    put_text(out, data.about);
    out.u32(static_cast<std::uint32_t>(data.answers.size()));
    for (const auto& [question, reply] : data.answers) {
        out.u32(static_cast<std::uint32_t>(question.first));
        put_text(out, question.second);
        put_text(out, reply);
    }
    write_file(file, out.data() + fingerprint().add(out.data()).hex());
}

golden_data read_golden(const std::filesystem::path& file) {
    const std::string name = file.string();
    std::ifstream in(file, std::ios::binary);
    if (!in) throw grader_error(tr("{0}: golden data not found (or not readable)", {name}));
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (bytes.compare(0, magic.size(), magic) != 0)
        throw grader_error(tr("{0}: not golden data (it does not start with {1})", {name, magic}));
    if (bytes.size() < magic.size() + 4 + checksum_size) throw grader_error(tr("{0}: cut short", {name}));
    try {
        wire_reader header(std::string_view(bytes).substr(magic.size()));
        if (const std::uint32_t version = header.u32(); version != golden_format_version)
            throw grader_error(
                tr("{0}: golden data of format version {1}; this grader reads version {2} (make "
                   "the kit again with this grader)",
                   {name, std::to_string(version), std::to_string(golden_format_version)}));
    } catch (const wire_error&) {
        throw grader_error(tr("{0}: cut short", {name}));
    }
    const std::string_view body = std::string_view(bytes).substr(0, bytes.size() - checksum_size);
    if (fingerprint().add(body).hex() != bytes.substr(body.size()))
        throw grader_error(tr("{0}: the checksum does not match: the file is damaged or was edited (take it "
                              "again from the kit)",
                              {name}));
    golden_data data;
    try {
        wire_reader r(body.substr(magic.size() + 4));
        data.about = r.text(1u << 20);
        const std::uint32_t count = r.u32();
        for (std::uint32_t k = 0; k < count; ++k) {
            const auto t = static_cast<task>(r.u32());
            std::string request = r.text(UINT32_MAX);
            data.answers.emplace(std::make_pair(t, std::move(request)), r.text(UINT32_MAX));
        }
        r.expect_end();
    } catch (const wire_error& e) {
        throw grader_error(tr("{0}: malformed: {1}", {name, e.what()}));
    }
    return data;
}

} // namespace grader
