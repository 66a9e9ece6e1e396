#include "report/report_files.hpp"

#include "report/json_report.hpp"
#include "report/junit_report.hpp"
#include "report/markdown_report.hpp"
#include "submission/submission.hpp"

#include <fstream>

namespace grader {

void write_file(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw grader_error(file.string() + ": cannot write the report");
}

void write_reports(const grade_report& report, const std::filesystem::path& out_dir) {
    write_file(out_dir / "report.json", to_json(report));
    write_file(out_dir / "report.xml", to_junit_xml(report));
    write_file(out_dir / "report.md", to_markdown(report));
}

} // namespace grader
