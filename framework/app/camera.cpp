#include "app/camera.hpp"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

namespace fw {

glm::vec3 orbit_camera::position() const {
    const glm::vec3 direction{std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                              std::cos(pitch) * std::cos(yaw)};
    return target + distance * direction;
}

glm::mat4 orbit_camera::view() const {
    return glm::lookAt(position(), target, glm::vec3(0.f, 1.f, 0.f));
}

glm::mat4 orbit_camera::projection(float aspect) const {
    return glm::perspective(fov_y, aspect, 0.05f, 50.f);
}

void orbit_camera::orbit(float delta_yaw, float delta_pitch) {
    yaw += delta_yaw;
    pitch = std::clamp(pitch + delta_pitch, -1.5f, 1.5f);
}

void orbit_camera::zoom(float factor) {
    distance = std::clamp(distance * factor, 0.5f, 20.f);
}

glm::mat4 model_matrix() {
    return glm::rotate(glm::mat4(1.f), glm::radians(-90.f), glm::vec3(1.f, 0.f, 0.f));
}

} // namespace fw
