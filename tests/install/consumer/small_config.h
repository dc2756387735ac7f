/* A custom configuration built by the consumer with vp_add_library from the installed tree. */
#ifndef SMALL_CONFIG_H
#define SMALL_CONFIG_H
#define VP_MAX_OBSTACLES 8
#define VP_MAX_POLY_VERTS 6
#endif
