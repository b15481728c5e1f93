#version 450
// Flat colour from push constants.
layout(push_constant) uniform Push { vec4 color; };
layout(location = 0) out vec4 out_color;
void main() { out_color = color; }
