#include "messages/catalog.hpp"

#include <array>

namespace grader {

std::span<const std::span<const translation>> russian_catalog() {
    static const std::array<std::span<const translation>, 5> parts{
        russian_static_checks(), russian_animation_checks(), russian_bonus_checks(), russian_reports(),
        russian_grading()};
    return parts;
}

} // namespace grader
