// Varyings from facade.vert to the facade fragment shaders (flat and grammar alike).
#ifndef POLIS_FACADE_INPUTS_GLSL
#define POLIS_FACADE_INPUTS_GLSL

#ifdef POLIS_FACADE_VERTEX
#define POLIS_FACADE_IO out
#else
#define POLIS_FACADE_IO in
#endif

layout(location = 0) POLIS_FACADE_IO vec3 io_world_position;
layout(location = 1) POLIS_FACADE_IO vec2 io_facade_uv;  // metres along / above the wall base
layout(location = 2) flat POLIS_FACADE_IO vec3 io_normal;
layout(location = 3) flat POLIS_FACADE_IO vec4 io_colour;      // rgb wall colour, w storeys
layout(location = 4) flat POLIS_FACADE_IO vec2 io_size;        // width, height (m)
layout(location = 5) flat POLIS_FACADE_IO uvec4 io_ids;        // as FacadeInstance::ids
layout(location = 6) flat POLIS_FACADE_IO vec4 io_entrances;
layout(location = 7) flat POLIS_FACADE_IO uint io_facade;      // instance index in its piece
layout(location = 8) flat POLIS_FACADE_IO vec3 io_start;       // wall start at its base

#endif
