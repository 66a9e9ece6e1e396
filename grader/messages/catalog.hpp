#pragma once
// The Russian catalog: each English message of the grader (messages/translate.hpp) with its
// translation. One part per area of the grader, each in a file of its own (russian_*.cpp), so that
// whoever changes a check finds its messages in one place.
//
// Translating: keep the slides' names as they are (bone_rotation, stages.cpp, poses); keep every
// "{N}" of the English; a plural message has three forms (one|few|many: 1, 2..4, 5..20).

#include <span>
#include <string_view>

namespace grader {

struct translation {
    std::string_view english, russian;
};

std::span<const translation> russian_static_checks();    // stages 1 to 3, the comparisons
std::span<const translation> russian_animation_checks(); // stages 4 and 5, the images, timing
std::span<const translation> russian_bonus_checks();     // stage 6
std::span<const translation> russian_reports();          // console, Markdown, HTML, JUnit, class tables
std::span<const translation> russian_grading();          // building, the sandbox, intake, the command line

// All parts, in the order above.
std::span<const std::span<const translation>> russian_catalog();

} // namespace grader
