// Every law part, in the order they depend on each other; included inside the ISA namespace.
#include "law_lanes.inl"
#include "cohesion.inl"
#include "liquid_bridge.inl"
#include "normal_walton_braun.inl"
#include "normal_hooke.inl"
#include "tangential_cundall_strack.inl"
#include "tangential_history.inl"
#include "rolling.inl"
