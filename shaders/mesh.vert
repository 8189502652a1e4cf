#version 450
// The vertices arrive posed in world space by the compute pass (shaders/rotate.comp) or by the
// CPU reference: this shader applies only view and projection. Built twice: mesh.vert, and
// mesh_colored.vert with VERTEX_COLORS, which reads vertex colours from binding 2 (only the
// colored pipelines declare it; gpu/mesh_pipeline.hpp). Both write vertexColor, white without.
#extension GL_GOOGLE_include_directive : require
#include "mesh_vertex.glsl"
