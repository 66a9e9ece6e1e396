// Compiled by the tests quat_layout_* (tests/CMakeLists.txt), never built into a program: a student's
// stages.cpp in miniature, which sees glm::quat only through the framework's stage interface.

#include "stages.hpp"
