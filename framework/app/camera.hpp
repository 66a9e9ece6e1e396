#pragma once
// An orbit camera around the figure, Y up (the model matrix turns the Z-up model upright).

#include <glm/glm.hpp>

namespace fw {

struct orbit_camera {
    float yaw = 0.f;     // radians about the vertical axis; 0 looks at the figure's front
    float pitch = 0.12f; // radians above the horizon
    float distance = 2.9f;
    glm::vec3 target{0.f, 0.85f, 0.f};
    float fov_y = glm::radians(45.f);

    glm::vec3 position() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;

    void orbit(float delta_yaw, float delta_pitch); // keeps the pitch off the poles
    void zoom(float factor);                        // distance *= factor, within limits
};

// The model stands Z-up, feet at z = 0, as in the course's data; this turns it Y-up.
glm::mat4 model_matrix();

} // namespace fw
