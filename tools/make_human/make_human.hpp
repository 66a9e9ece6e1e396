#pragma once
// Our own skinned human for assets/human: a mesh polygonised from a signed distance field of the body,
// a 51-bone skeleton with fingers, two-bone skin weights and the six poses of a looping dance; and,
// from another plan, the same body in other proportions (assets/short_human).
// A pure function: every call returns the same model, bit for bit, on every platform, so the committed
// files can be checked against it.
//
// Z up, feet on z = 0, 1.76 tall, facing -Y (the character's left hand is at +X), arms 30 degrees
// below horizontal, about 1.57 from fingertip to fingertip. The app turns it Y up with rotate(-90
// degrees about X), which makes it face the +Z camera.

#include "body_plan.hpp"

#include "model/model.hpp"

// assets/human with the standard plan; assets/short_human with human::short_plan() (body_plan.hpp).
model make_human(const human::body_plan& plan = human::standard_plan());
