#version 330 core
// The skeleton overlay: bone segments already posed on the CPU, in model space.

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

layout (location = 0) in vec3 in_position;
layout (location = 1) in vec3 in_color;

out vec3 color;

void main()
{
    color = in_color;
    gl_Position = projection * view * model * vec4(in_position, 1.0);
}
