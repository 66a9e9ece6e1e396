// The student kit's grader: grader/instructor_only/ is left out of the kit, so it has no code of
// the mistake models, and takes their answers from the golden data (public mode) instead.

#include "base/grader_error.hpp"
#include "checks/mistake_models.hpp"

namespace grader {

std::unique_ptr<task_source> with_mistake_models(const task_source&, const model&) {
    throw grader_error("this grader was built without grader/instructor_only/ (the student kit): it "
                       "grades in public mode only, against grader/golden/public.golden");
}

} // namespace grader
