// The instructor's grader answers the mistake models' questions itself (checks/mistake_models.hpp).

#include "checks/mistake_models.hpp"
#include "instructor_only/ways.hpp"
#include "runner/wire.hpp"

namespace grader {
namespace {

class mistake_models : public task_source {
  public:
    mistake_models(const task_source& reference, const model& human) : reference_(reference), human_(human) {}
    task_reply run(task t, const std::string& request) const override {
        if (t != composition_ways && t != blend_ways && t != easing_ways && t != skinning_ways &&
            t != dq_skinning_ways)
            return reference_.run(t, request);
        task_reply reply;
        try {
            reply.payload = t == composition_ways   ? composition_ways_reply(human_, request)
                            : t == skinning_ways    ? skinning_ways_reply(human_, request)
                            : t == dq_skinning_ways ? dq_skinning_ways_reply(human_, request)
                            : t == blend_ways       ? blend_ways_reply(request)
                                                    : easing_ways_reply(request);
        } catch (const wire_error& e) { // the checks' own request: the grader's fault
            reply.blame = fault::grader;
            reply.problem = e.what();
            return reply;
        }
        reply.ok = true;
        reply.status = reply_status::ok;
        return reply;
    }

  private:
    const task_source& reference_;
    const model& human_;
};

} // namespace

std::unique_ptr<task_source> with_mistake_models(const task_source& reference, const model& human) {
    return std::make_unique<mistake_models>(reference, human);
}

} // namespace grader
