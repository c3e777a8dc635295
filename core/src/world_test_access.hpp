// White-box access to a world's internals for the engine's own tests (fault injection).
#pragma once
#include "world_impl.hpp"

namespace dem::detail {
struct WorldTestAccess {
  static World::Impl& impl(World& w) { return *w.impl_; }
};
}  // namespace dem::detail
