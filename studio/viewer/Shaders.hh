#pragma once
/// @file Shaders.hh
/// GLSL 3.30 core sources of the viewer's passes (shading with a head light, ID picking,
/// flat overlays, the background gradient).
namespace studio::shaders {

extern const char* const meshVertex;       ///< surfaces and panels: position, normal, colour, panel id
extern const char* const instanceVertex;   ///< balls and struts: one mesh, per-instance matrix and colour
extern const char* const shadeFragment;    ///< head light, two-sided, colour alpha kept
extern const char* const pickFragment;     ///< writes (slot, primitive) into an RG32UI target
extern const char* const flatVertex;       ///< overlays and wireframe: position, colour, point size, depth offset
extern const char* const segmentVertex;    ///< overlay segments as screen-space quads of a pixel width
extern const char* const flatFragment;
extern const char* const backgroundVertex; ///< a full-screen triangle from gl_VertexID
extern const char* const backgroundFragment;

}  // namespace studio::shaders
