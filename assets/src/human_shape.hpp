#pragma once
// The human's surfaces as signed distance fields (sdf.hpp): the clothed body (one smooth union
// of cones and ellipsoids) and each hand (a palm box, a thumb and four finger chains that never
// fuse with each other). Built from the same layout as the skeleton (human_layout.hpp).

#include "assets/src/sdf.hpp"
#include "assets/src/skeleton.hpp"

namespace intent::assets {

// The clothed body without hands (skin, shirt, trousers, shoes, hair, eyes).
Shape bodyShape();
// One hand with the end of its forearm, skin only.
Shape handShape(Side side);

}  // namespace intent::assets
