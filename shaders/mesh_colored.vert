#version 450
// mesh.vert with vertex colours: see mesh_vertex.glsl.
#extension GL_GOOGLE_include_directive : require
#define VERTEX_COLORS
#include "mesh_vertex.glsl"
