#include "report/report_files.hpp"

#include "report/json_report.hpp"
#include "report/junit_report.hpp"
#include "report/markdown_report.hpp"

namespace grader {

void write_reports(const grade_report& report, const std::filesystem::path& out_dir) {
    write_file(out_dir / "report.json", to_json(report));
    write_file(out_dir / "report.xml", to_junit_xml(report));
    write_file(out_dir / "report.md", to_markdown(report));
}

} // namespace grader
