#version 450
// One trivial shade per pixel: what this device does at best per pixel after the prepass.
layout(location = 0) out vec4 out_colour;

void main() { out_colour = vec4(0.5, 0.5, 0.5, 1.0); }
