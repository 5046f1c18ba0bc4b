// The three kinds of resource the paper's world holds ("Environment and survival task"): the
// world places them, the senses see them, the navigation remembers them, the renderer colours
// them. Arrays over the kinds are indexed by static_cast<int>(ResourceType).
#pragma once

namespace animat {

enum class ResourceType : int { E = 0, Ep = 1, DA = 2 };
inline constexpr int kResourceTypes = 3;

}  // namespace animat
